#include "assessment/assessment.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "crane/axis_control.h"
#include "physics/contact.h"
#include "physics/faults.h"

namespace rig::assessment {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// The load hangs (lifted): the main crane tied and the hooks carrying 90 % of its weight (as the
// headless summary's lowest clearance while lifted).
bool Lifted(const physics::Simulation& sim) {
  double total = 0.0;
  for (int i = 0; i < sim.crane_count(); ++i) total += sim.readings(i).hook_load_n;
  return sim.readings(0).tied_slings > 0 && total > 0.9 * sim.load_weight_n();
}

}  // namespace

void Assessor::AfterStep(const physics::Simulation& sim) {
  if (names_.empty()) {
    names_ = sim.crane_names();
    cranes_.resize(names_.size());
  }
  const double dt = sim.dt_s();
  bool all_tied = sim.crane_count() > 1;
  for (int i = 0; i < sim.crane_count(); ++i) all_tied = all_tied && sim.readings(i).tied_slings > 0;
  for (int i = 0; i < sim.crane_count(); ++i) {
    const physics::CraneReadings& r = sim.readings(i);
    PerCrane& c = cranes_[static_cast<size_t>(i)];
    const bool tied = r.tied_slings > 0;
    if (tied && !r.lmi.rated && r.hook_load_n > 0.1 * sim.load_weight_n()) c.off_chart_s += dt;
    if (tied && r.lmi.rated) {
      c.peak_pct = std::max(c.peak_pct, r.lmi.filtered_capacity_pct);
      if (r.lmi.rated_capacity_n > 0.0) {
        c.max_side_pct = std::max(c.max_side_pct, 100.0 * r.hook_load_n * std::sin(r.cable_angle_rad) / r.lmi.rated_capacity_n);
      }
      if (r.lmi.filtered_capacity_pct >= 90.0) c.above_90_s += dt;
    }
    if (tied) c.max_angle_rad = std::max(c.max_angle_rad, r.cable_angle_rad);
    const bool blocking = r.lmi.state == crane::LmiState::kBlocking;
    if (blocking && !c.was_blocking) ++c.blocks;
    if (blocking) c.blocked_s += dt;
    c.was_blocking = blocking;
    if (all_tied && !r.lmi.tandem_ok) c.tandem_s += dt;
  }
  const double supported = sim.load_supported_fraction();
  if (all_tied && supported > 0.1 && supported < 0.9 && sim.load_tilt_rad() < 0.5) {
    const double d = sim.control(0).joints.velocity[crane::kHoist] - sim.control(1).joints.velocity[crane::kHoist];
    mismatch_sq_s_ += d * d * dt;
    mismatch_peak_ = std::max(mismatch_peak_, std::abs(d));
    liftoff_s_ += dt;
  }
  if (all_tied && supported < 0.9) {
    const double d = sim.control(0).joints.velocity[crane::kSlew] - sim.control(1).joints.velocity[crane::kSlew];
    slew_mismatch_peak_ = std::max(slew_mismatch_peak_, std::abs(d) * kRadToDeg);
  }
  if (set_down_at_s_ < 0.0 && sim.load_supported_fraction() > 0.9 && sim.load_tilt_rad() > 80.0 / kRadToDeg) {
    set_down_at_s_ = sim.time_s();
  }
  if (Lifted(sim)) {
    lifted_ = true;
    max_speed_ = std::max(max_speed_, sim.load_speed_m_s());
    min_clearance_ = std::min(min_clearance_, sim.load_clearance_m());
  }
  const auto& events = sim.events();
  for (; events_seen_ < events.size(); ++events_seen_) {
    const physics::CollisionEvent& e = events[events_seen_];
    if (!e.clash) continue;
    ++clashes_;
    if (e.time_s - last_clash_s_ >= 2.0) ++incidents_;
    last_clash_s_ = e.time_s;
    for (int i = 0; i < static_cast<int>(cranes_.size()); ++i) {
      if (e.a.crane_index == i || e.b.crane_index == i) ++cranes_[static_cast<size_t>(i)].clashes;
    }
    if (e.depth_m > deepest_m_ || clashes_ == 1) {
      deepest_m_ = e.depth_m;
      deepest_time_s_ = e.time_s;
      deepest_a_ = physics::DescribeGeom(e.a, names_);
      deepest_b_ = physics::DescribeGeom(e.b, names_);
    }
  }
  WatchFaults(sim, all_tied);
  // Within the curve's range of rise only: near vertical the tail comes in with the main hook
  // still, so the tilt is no longer a function of the rise (the curve ends where the rise did).
  if (curve_ != nullptr && !curve_->empty() && phase_.Update(sim) && phase_.rise_m() <= curve_->rise_m.back()) {
    const double d = sim.load_tilt_rad() * kRadToDeg - curve_->TiltAt(phase_.rise_m());
    if (std::abs(d) > dev_max_) {
      dev_max_ = std::abs(d);
      dev_signed_ = d;
      dev_rise_ = phase_.rise_m();
    }
    dev_sq_s_ += d * d * dt;
    dev_s_ += dt;
  }
}

namespace {

// Whether a stick moved by more than 0.05; `skip_axis` (0..3, -1 none) is left out.
bool SticksMoved(const crane::OperatorCommand& a, const crane::OperatorCommand& b, int skip_axis) {
  constexpr double kMoved = 0.05;
  const std::array<double, crane::kAxisCount> sa = crane::SticksOf(a), sb = crane::SticksOf(b);
  for (int k = 0; k < crane::kAxisCount; ++k) {
    if (k != skip_axis && std::abs(sa[k] - sb[k]) > kMoved) return true;
  }
  return false;
}

}  // namespace

// Each fault from the step it begins acting: the target crane's sticks then, the first change of
// them (the trainee's reaction) and whether the lift stayed safe over the watch window.
void Assessor::WatchFaults(const physics::Simulation& sim, bool all_tied) {
  const double t = sim.time_s();
  const auto& faults = sim.faults();
  const int cranes = std::min(sim.crane_count(), 2);
  for (size_t i = 0; i < faults.size() && i < faults_.size(); ++i) {
    const physics::Fault& f = faults[i];
    FaultWatch& w = faults_[i];
    if (!w.begun) {
      if (!f.ActiveAt(t)) continue;
      w.begun = true;
      w.start_s = t;
      w.end_s = t + std::max(kWatchS, f.duration_s);
      w.clashes_at_start = clashes_;
      for (int c = 0; c < cranes; ++c) {
        w.sticks[static_cast<size_t>(c)] = sim.control(c).command;
        w.e_stop[static_cast<size_t>(c)] = sim.control(c).e_stop;
      }
    }
    if (t > w.end_s) continue;
    // The trainee's sticks, not what physics did to them: a held crane (link lost, stalled,
    // dead-man) has its sticks zeroed by the link layer, a stuck axis is the fault's own value.
    const int stuck = f.kind == physics::FaultKind::kStuckControl ? static_cast<int>(f.values[0]) : -1;
    for (int c = 0; c < cranes; ++c) {
      if (f.crane >= 0 && c != f.crane) continue;
      const physics::CraneReadings& r = sim.readings(c);
      const physics::CraneControl& k = sim.control(c);
      const bool moved = !k.held && SticksMoved(k.command, w.sticks[static_cast<size_t>(c)], stuck);
      if (!w.reacted && (moved || (k.e_stop && !w.e_stop[static_cast<size_t>(c)]))) {
        w.reacted = true;
        w.reaction_s = t - w.start_s;
      }
      if (r.lmi.state == crane::LmiState::kBlocking || (all_tied && !r.lmi.tandem_ok)) w.unsafe = true;
      if (r.lmi.rated && r.tied_slings > 0) w.peak_pct = std::max(w.peak_pct, r.lmi.filtered_capacity_pct);
    }
    if (clashes_ > w.clashes_at_start) w.unsafe = true;
  }
}

Figures Assessor::Now(const physics::Simulation& sim) const {
  Figures f;
  const std::vector<std::string> names = names_.empty() ? sim.crane_names() : names_;
  for (size_t i = 0; i < names.size(); ++i) {
    const PerCrane c = i < cranes_.size() ? cranes_[i] : PerCrane{};
    CraneFigures cf;
    cf.name = names[i];
    cf.peak_capacity_pct = c.peak_pct;
    cf.at_or_above_90_pct_s = c.above_90_s;
    cf.lmi_blocks = c.blocks;
    cf.lmi_blocked_s = c.blocked_s;
    cf.tandem_exceeded_s = c.tandem_s;
    cf.max_cable_angle_deg = c.max_angle_rad * kRadToDeg;
    cf.max_side_load_pct = c.max_side_pct;
    cf.off_chart_loaded_s = c.off_chart_s;
    cf.clashes = c.clashes;
    f.cranes.push_back(cf);
  }
  for (size_t i = 0; i < sim.faults().size() && i < faults_.size(); ++i) {
    const FaultWatch& w = faults_[i];
    if (!w.begun) continue;
    const physics::Fault& fault = sim.faults()[i];
    FaultResponse r;
    r.fault = static_cast<int>(i);
    r.kind = physics::FaultKindName(fault.kind);
    r.crane = fault.crane >= 0 && static_cast<size_t>(fault.crane) < names.size() ? names[static_cast<size_t>(fault.crane)]
                                                                                 : "site";
    r.start_s = w.start_s;
    r.reaction_s = w.reaction_s;
    r.load_safe = !w.unsafe;
    r.peak_capacity_pct = w.peak_pct;
    r.window_s = std::min(sim.time_s(), w.end_s) - w.start_s;
    f.fault_responses.push_back(r);
  }
  f.clashes = clashes_;
  f.clash_incidents = incidents_;
  f.deepest_clash_m = deepest_m_;
  if (clashes_ > 0) {
    char when[32];
    std::snprintf(when, sizeof when, " at %.1f s", deepest_time_s_);
    f.deepest_clash = deepest_a_ + " vs " + deepest_b_ + when;
  }
  f.liftoff_s = liftoff_s_;
  f.liftoff_mismatch_rms_m_s = liftoff_s_ > 0.0 ? std::sqrt(mismatch_sq_s_ / liftoff_s_) : 0.0;
  f.liftoff_mismatch_peak_m_s = mismatch_peak_;
  f.slew_mismatch_tandem_peak_deg_s = slew_mismatch_peak_;
  f.max_load_speed_lifted_m_s = max_speed_;
  f.min_clearance_lifted_m = lifted_ ? min_clearance_ : -1.0;
  f.time_s = set_down_at_s_ >= 0.0 ? set_down_at_s_ : sim.time_s();
  f.set_down = sim.load_supported_fraction() > 0.9 && sim.load_tilt_rad() > 80.0 / kRadToDeg;
  f.set_down_error_m = sim.set_down_error_m();
  f.off_vertical_deg = 90.0 - sim.load_tilt_rad() * kRadToDeg;
  f.planned_curve = curve_ != nullptr && !curve_->empty();
  f.tilt_deviation_max_deg = dev_max_;
  f.tilt_deviation_signed_deg = dev_signed_;
  f.tilt_deviation_at_rise_m = dev_rise_;
  f.tilt_deviation_rms_deg = dev_s_ > 0.0 ? std::sqrt(dev_sq_s_ / dev_s_) : 0.0;
  return f;
}

namespace {

void Add(Score* s, const std::string& figure, const std::string& who, double value, const std::string& unit,
         double penalty) {
  s->items.push_back({figure, who, value, unit, std::max(0.0, penalty)});
  s->total -= std::max(0.0, penalty);
}

}  // namespace

Score Grade(const Figures& f, const Weights& w, bool final) {
  Score s;
  for (const CraneFigures& c : f.cranes) {
    Add(&s, "peak_capacity_pct", c.name, c.peak_capacity_pct, "%", w.per_pct_above_90 * (c.peak_capacity_pct - 90.0));
    Add(&s, "at_or_above_90_pct_s", c.name, c.at_or_above_90_pct_s, "s", w.per_s_at_or_above_90 * c.at_or_above_90_pct_s);
    Add(&s, "lmi_blocks", c.name, c.lmi_blocks, "count", w.per_lmi_block * c.lmi_blocks);
    Add(&s, "tandem_exceeded_s", c.name, c.tandem_exceeded_s, "s", w.per_s_tandem_exceeded * c.tandem_exceeded_s);
    Add(&s, "off_chart_loaded_s", c.name, c.off_chart_loaded_s, "s", w.per_s_off_chart * c.off_chart_loaded_s);
    Add(&s, "max_side_load_pct", c.name, c.max_side_load_pct, "% of rated",
        w.per_pct_side_load * (c.max_side_load_pct - w.side_load_allowance_pct));
  }
  for (const FaultResponse& r : f.fault_responses) {
    const std::string who = r.kind + " #" + std::to_string(r.fault) + " (" + r.crane + ")";
    Add(&s, "fault_load_not_safe", who, r.load_safe ? 0.0 : 1.0, "count", r.load_safe ? 0.0 : w.per_unsafe_fault);
    // No reaction within the window counts as the whole window.
    const double reaction = r.reaction_s >= 0.0 ? r.reaction_s : r.window_s;
    Add(&s, "fault_reaction_s", who, reaction, "s", w.per_s_fault_reaction * (reaction - w.fault_reaction_allowance_s));
  }
  Add(&s, "clash_incidents", "pair", f.clash_incidents, "count", w.per_clash * f.clash_incidents);
  Add(&s, "deepest_clash_m", "pair", f.deepest_clash_m, "m", w.per_clash_depth_cm * 100.0 * f.deepest_clash_m);
  Add(&s, "liftoff_mismatch_peak_m_s", "pair", f.liftoff_mismatch_peak_m_s, "m/s",
      w.per_cm_s_liftoff_mismatch * 100.0 * (f.liftoff_mismatch_peak_m_s - w.liftoff_mismatch_allowance_m_s));
  Add(&s, "slew_mismatch_tandem_peak_deg_s", "pair", f.slew_mismatch_tandem_peak_deg_s, "deg/s",
      w.per_deg_s_slew_mismatch * (f.slew_mismatch_tandem_peak_deg_s - w.slew_mismatch_allowance_deg_s));
  Add(&s, "time_s", "pair", f.time_s, "s", w.per_min_over_target * (f.time_s - w.target_time_s) / 60.0);
  if (f.planned_curve) {
    Add(&s, "tilt_vs_planned_curve_deg", "pair", f.tilt_deviation_max_deg, "deg",
        w.per_deg_tilt_deviation * (f.tilt_deviation_max_deg - w.tilt_deviation_allowance_deg));
  }
  if (f.set_down) {
    Add(&s, "set_down_error_m", "pair", f.set_down_error_m, "m",
        w.per_cm_set_down_error * 100.0 * (f.set_down_error_m - w.set_down_allowance_m));
    Add(&s, "off_vertical_deg", "pair", f.off_vertical_deg, "deg",
        w.per_deg_off_vertical * (std::abs(f.off_vertical_deg) - w.verticality_allowance_deg));
  } else if (final) {
    Add(&s, "not_set_down", "pair", 1.0, "count", w.not_set_down);
  }
  s.total = std::max(0.0, s.total);
  return s;
}

nlohmann::json ToJson(const Figures& f, const Weights& w) {
  const Score s = Grade(f, w, true);
  nlohmann::json j;
  nlohmann::json cranes = nlohmann::json::array();
  for (const CraneFigures& c : f.cranes) {
    cranes.push_back({{"name", c.name},
                      {"peak_capacity_pct", c.peak_capacity_pct},
                      {"at_or_above_90_pct_s", c.at_or_above_90_pct_s},
                      {"lmi_blocks", c.lmi_blocks},
                      {"lmi_blocked_s", c.lmi_blocked_s},
                      {"tandem_exceeded_s", c.tandem_exceeded_s},
                      {"max_cable_angle_deg", c.max_cable_angle_deg},
                      {"max_side_load_pct", c.max_side_load_pct},
                      {"off_chart_loaded_s", c.off_chart_loaded_s},
                      {"clashes", c.clashes}});
  }
  j["cranes"] = cranes;
  nlohmann::json responses = nlohmann::json::array();
  for (const FaultResponse& r : f.fault_responses) {
    responses.push_back({{"fault", r.fault},
                         {"kind", r.kind},
                         {"crane", r.crane},
                         {"start_s", r.start_s},
                         {"reaction_s", r.reaction_s < 0 ? nlohmann::json(nullptr) : nlohmann::json(r.reaction_s)},
                         {"load_safe", r.load_safe},
                         {"peak_capacity_pct", r.peak_capacity_pct},
                         {"watched_s", r.window_s}});
  }
  j["fault_responses"] = responses;
  j["pair"] = {{"clashes", f.clashes},
               {"clash_incidents", f.clash_incidents},
               {"deepest_clash_m", f.deepest_clash_m},
               {"deepest_clash", f.deepest_clash.empty() ? nlohmann::json(nullptr) : nlohmann::json(f.deepest_clash)},
               {"liftoff_mismatch_rms_m_s", f.liftoff_mismatch_rms_m_s},
               {"liftoff_mismatch_peak_m_s", f.liftoff_mismatch_peak_m_s},
               {"liftoff_window_s", f.liftoff_s},
               {"slew_mismatch_tandem_peak_deg_s", f.slew_mismatch_tandem_peak_deg_s},
               {"max_load_speed_lifted_m_s", f.max_load_speed_lifted_m_s},
               {"min_clearance_lifted_m",
                f.min_clearance_lifted_m < 0 ? nlohmann::json(nullptr) : nlohmann::json(f.min_clearance_lifted_m)},
               {"time_s", f.time_s},
               {"set_down", f.set_down},
               {"set_down_error_m", f.set_down_error_m},
               {"off_vertical_deg", f.off_vertical_deg},
               {"planned_curve", f.planned_curve}};
  if (f.planned_curve) {
    j["pair"]["tilt_deviation_max_deg"] = f.tilt_deviation_max_deg;
    j["pair"]["tilt_deviation_signed_deg"] = f.tilt_deviation_signed_deg;
    j["pair"]["tilt_deviation_at_rise_m"] = f.tilt_deviation_at_rise_m;
    j["pair"]["tilt_deviation_rms_deg"] = f.tilt_deviation_rms_deg;
  }
  nlohmann::json items = nlohmann::json::array();
  for (const Item& i : s.items) {
    items.push_back({{"figure", i.figure}, {"who", i.who}, {"value", i.value}, {"unit", i.unit}, {"penalty", i.penalty}});
  }
  j["score"] = s.total;
  j["score_before_set_down"] = Grade(f, w, false).total;
  j["breakdown"] = items;
  return j;
}

std::string OneLine(const Figures& f, const Score& s) {
  std::string text;
  char part[96];
  std::snprintf(part, sizeof part, "%.0f/100:", s.total);
  text = part;
  for (size_t i = 0; i < f.cranes.size(); ++i) {
    std::snprintf(part, sizeof part, "%s %s %.0f %%%s", i == 0 ? "" : ",", f.cranes[i].name.c_str(),
                  f.cranes[i].peak_capacity_pct, i == 0 ? " of chart at peak" : "");
    text += part;
  }
  std::snprintf(part, sizeof part, "; %d clash incidents; lift-off mismatch %.1f cm/s; ", f.clash_incidents,
                100.0 * f.liftoff_mismatch_peak_m_s);
  text += part;
  if (f.set_down) {
    std::snprintf(part, sizeof part, "set down %.2f m off, %.1f deg off vertical", f.set_down_error_m,
                  std::abs(f.off_vertical_deg));
  } else {
    std::snprintf(part, sizeof part, "not set down (%.0f s)", f.time_s);
  }
  text += part;
  return text.substr(0, 160);
}

}  // namespace rig::assessment
