#include "physics/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace rig::physics {
namespace {

constexpr double kTieTolerance_m = 1.0;

double WrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

class Fnv1a {
 public:
  void Add(const void* data, size_t n) {
    const auto* p = static_cast<const uint8_t*>(data);
    for (size_t i = 0; i < n; ++i) {
      hash_ ^= p[i];
      hash_ *= 0x100000001b3ull;
    }
  }
  void Add(double v) { Add(&v, sizeof v); }
  void Add(int64_t v) { Add(&v, sizeof v); }
  uint64_t value() const { return hash_; }

 private:
  uint64_t hash_ = 0xcbf29ce484222325ull;
};

}  // namespace

void ResolveInitialJoints(Scenario* scenario) {
  const LoadParams& load = scenario->load;
  const Eigen::Matrix3d rot = InitialLoadRotation(load);
  for (CraneSetup& setup : scenario->cranes) {
    const crane::CraneGeometry& g = setup.crane.geometry;
    auto& q = setup.initial_joints;
    std::vector<Eigen::Vector3d> lugs;
    for (const std::string& name : setup.rigging.lugs) {
      for (const Lug& lug : load.lugs) {
        if (lug.name == name) lugs.push_back(load.initial_position_m + rot * lug.position_load_m);
      }
    }
    if (lugs.empty()) {
      throw std::invalid_argument("crane '" + setup.crane.name + "': no lugs to rig to");
    }
    Eigen::Vector3d mid = Eigen::Vector3d::Zero();
    for (const auto& l : lugs) mid += l;
    mid /= static_cast<double>(lugs.size());
    const double travel = std::isnan(q[crane::kTravel]) ? 0.0 : q[crane::kTravel];
    q[crane::kTravel] = travel;
    const double bx = g.x0_m + travel * std::cos(g.theta1_rad);
    const double by = g.y0_m + travel * std::sin(g.theta1_rad);
    const double dx = mid.x() - bx, dy = mid.y() - by;
    const double r = std::hypot(dx, dy);
    if (std::isnan(q[crane::kLuff])) {
      if (r <= std::abs(g.d3_m)) {
        throw std::invalid_argument("crane '" + setup.crane.name + "': lugs inside the lateral offset");
      }
      const double s3 = (g.a2_m + std::sqrt(r * r - g.d3_m * g.d3_m)) / g.d4_m;
      if (s3 <= 0.0 || s3 >= 1.0) {
        throw std::invalid_argument("crane '" + setup.crane.name + "': boom cannot reach radius " +
                                    std::to_string(r) + " m");
      }
      q[crane::kLuff] = std::asin(s3);
    }
    if (std::isnan(q[crane::kSlew])) {
      const double u = g.a2_m - std::sin(q[crane::kLuff]) * g.d4_m, v = -g.d3_m;
      q[crane::kSlew] = WrapAngle(std::atan2(dy, dx) - std::atan2(v, u) - g.theta1_rad);
    }
    if (std::isnan(q[crane::kHoist])) {
      const crane::BoomPose pose = crane::ComputeBoomPose(g, q);
      const RiggingParams& rp = setup.rigging;
      // Height of the sling tops below the tip for rope length 0.
      double top_below_tip = rp.hook_block_size_m.z();
      if (rp.spreader_length_m > 0.0) top_below_tip += 0.5 * rp.spreader_section_m;
      double drop = 0.0;  // average vertical sling extent
      for (size_t s = 0; s < lugs.size(); ++s) {
        Eigen::Vector3d top = pose.tip_world_m;
        if (rp.spreader_length_m > 0.0 && lugs.size() == 2) {
          const Eigen::Vector3d dir = (lugs[1] - lugs[0]).normalized();
          top += (s == 0 ? -0.5 : 0.5) * rp.spreader_length_m * dir;
        }
        const double h = std::hypot(top.x() - lugs[s].x(), top.y() - lugs[s].y());
        if (h >= rp.sling_length_m) {
          throw std::invalid_argument("crane '" + setup.crane.name + "': sling too short for its lug");
        }
        drop += std::sqrt(rp.sling_length_m * rp.sling_length_m - h * h) + lugs[s].z();
      }
      drop /= static_cast<double>(lugs.size());
      q[crane::kHoist] = pose.tip_world_m.z() - top_below_tip - drop;
      if (q[crane::kHoist] <= 0.5) {
        throw std::invalid_argument("crane '" + setup.crane.name + "': boom tip too low for its rigging");
      }
    }
  }
}

Simulation::Simulation(const Scenario& scenario, BroadPhase broad_phase) : scenario_(scenario) {
  std::vector<Eigen::Vector3d> tips;
  std::vector<double> ropes;
  for (const CraneSetup& setup : scenario.cranes) {
    for (double v : setup.initial_joints) {
      if (!std::isfinite(v)) {
        throw std::invalid_argument("crane '" + setup.crane.name +
                                    "': initial joints unresolved (call ResolveInitialJoints)");
      }
    }
    controllers_.emplace_back(setup.crane.axes);
    charts_.emplace_back(setup.crane.load_chart);
    CraneControl control;
    control.joints.position = setup.initial_joints;
    state_.cranes.push_back(control);
    state_.stats.emplace_back();
    state_.lmi.push_back(crane::MakeLmiMemory(setup.crane, scenario.sim.dt_s));
    tips.push_back(crane::ComputeBoomPose(setup.crane.geometry, setup.initial_joints).tip_world_m);
    ropes.push_back(setup.initial_joints[crane::kHoist]);
  }
  suspension_ = std::make_unique<Suspension>(scenario, tips, ropes, broad_phase);
  readings_.resize(scenario.cranes.size());
  blocking_before_.assign(scenario.cranes.size(), 0);
  for (int i = 0; i < crane_count(); ++i) {
    const auto pose = crane::ComputeBoomPose(scenario.cranes[i].crane.geometry, state_.cranes[i].joints.position);
    suspension_->SetBoomLine(i, pose.foot_world_m, pose.tip_world_m);
  }
  // No step has run, so there is no rope tension to read yet: the window is primed by the first
  // step's reading.
  UpdateReadings(false);
  clearance_ = std::make_unique<ClearanceMonitor>(scenario, scenario.clearance);
  clearance_every_ = std::max<int64_t>(1, std::llround(scenario.clearance.period_s / scenario.sim.dt_s));
  boom_lines_.resize(scenario.cranes.size());
  ClearanceRecord never;
  never.least.distance_m = scenario.clearance.watch_m;
  state_.clearance_least.assign(clearance_->parts().size(), never);
  UpdateClearances(true);
}

int Simulation::AddFault(const Fault& fault) {
  std::string problem = FaultProblem(fault, crane_count());
  if (problem.empty() && fault.start_s < state_.time_s - 0.5 * scenario_.sim.dt_s) {
    problem = "start_s is in the past (a fault acts from now on)";
  }
  if (problem.empty() && state_.faults.size() >= kMaxFaults) {
    problem = "a session holds at most " + std::to_string(kMaxFaults) + " faults";
  }
  if (!problem.empty()) throw std::invalid_argument(std::string("fault ") + FaultKindName(fault.kind) + ": " + problem);
  Fault f = fault;
  f.cleared_at_s = -1.0;
  state_.faults.push_back(f);
  return static_cast<int>(state_.faults.size()) - 1;
}

bool Simulation::ClearFault(int id) {
  if (id < 0 || id >= static_cast<int>(state_.faults.size())) return false;
  Fault& f = state_.faults[static_cast<size_t>(id)];
  const bool running = f.cleared_at_s < 0.0 && (f.duration_s == 0.0 || state_.time_s < f.start_s + f.duration_s);
  if (!running) return false;
  f.cleared_at_s = state_.time_s;
  return true;
}

Eigen::Vector3d Simulation::WindAt(double time_s) const {
  const WindParams& w = scenario_.wind;
  Eigen::Vector3d v(w.speed_m_s * std::cos(w.direction_rad), w.speed_m_s * std::sin(w.direction_rad), 0.0);
  for (const Fault& f : state_.faults) {
    const double speed = WindFaultSpeed_m_s(f, time_s);
    if (speed != 0.0) v += speed * Eigen::Vector3d(std::cos(f.values[1]), std::sin(f.values[1]), 0.0);
  }
  return v;
}

void Simulation::ApplyBrakeSlip(int crane, double rope_before_m, double dt_s) {
  constexpr double kIdleStick = 0.02;
  CraneControl& c = state_.cranes[crane];
  if (std::abs(c.command.hoist_up) >= kIdleStick && !c.e_stop && !c.held) {  // the trainee hoists
    c.brake_slipping = false;
    return;
  }
  double slip_m_s = 0.0;
  for (const Fault& f : state_.faults) {
    if (f.kind == FaultKind::kHoistBrakeSlip && f.crane == crane && f.ActiveAt(state_.time_s)) slip_m_s += f.values[0];
  }
  if (slip_m_s == 0.0) {
    if (c.brake_slipping) {  // the brake grips again: the rope stops where it ran to
      c.brake_slipping = false;
      c.joints.position[crane::kHoist] = rope_before_m;
      c.joints.velocity[crane::kHoist] = 0.0;
    }
    return;
  }
  c.brake_slipping = true;
  const crane::AxisLimits& limits = scenario_.cranes[crane].crane.axes[crane::kHoist];
  // The brake does not hold: the rope runs out at the slip speed from where it was (whatever the
  // drive's ramp to a stop would have done).
  double& rope_m = c.joints.position[crane::kHoist];
  rope_m = std::min(limits.max, rope_before_m + slip_m_s * dt_s);
  c.joints.velocity[crane::kHoist] = rope_m < limits.max ? slip_m_s : 0.0;
}

double Simulation::set_down_error_m() const {
  const Eigen::Vector3d bottom = load_bottom_center_world_m();
  const Eigen::Vector3d& f = scenario_.foundation.center_m;
  return std::hypot(bottom.x() - f.x(), bottom.y() - f.y());
}

bool Simulation::FaultActive(FaultKind kind, int crane) const {
  for (const Fault& f : state_.faults) {
    if (f.kind == kind && f.crane == crane && f.ActiveAt(state_.time_s)) return true;
  }
  return false;
}

void Simulation::ApplySlewDrift(int crane, double slew_before_rad, double dt_s) {
  constexpr double kIdleStick = 0.02;
  CraneControl& c = state_.cranes[crane];
  if (std::abs(c.command.slew_left) >= kIdleStick && !c.e_stop && !c.held) {  // the trainee slews
    c.slew_drifting = false;
    return;
  }
  double residual = 0.0;
  for (const Fault& f : state_.faults) {
    if (f.kind == FaultKind::kSlewBrake && f.crane == crane && f.ActiveAt(state_.time_s)) residual = f.values[0];
  }
  // The brake only comes in once the drive has stopped the slew: a stick let go decelerates at the
  // axis's limit as always, and the drift starts from rest.
  if (!c.slew_drifting && c.joints.velocity[crane::kSlew] != 0.0) return;
  if (residual == 0.0) {
    if (c.slew_drifting) {  // the brake holds again where the crane turned to
      c.slew_drifting = false;
      c.joints.position[crane::kSlew] = slew_before_rad;
      c.joints.velocity[crane::kSlew] = 0.0;
    }
    return;
  }
  c.slew_drifting = true;
  // The line's pull on the tip (last step's tension, along tip -> hook) and the tip's motion per
  // radian of slew (central difference of the kinematics, settlement included): their product
  // is the torque the failed brake must resist.
  const CraneReadings& r = readings_[crane];
  const Eigen::Vector3d line = r.hook_world_m - r.boom.tip_world_m;
  if (!(line.norm() > 1e-6)) return;
  const Eigen::Vector3d force_n = r.hook_load_n * line.normalized();
  constexpr double kDq = 1e-6;
  std::array<double, crane::kAxisCount> q = c.joints.position;
  q[crane::kSlew] = slew_before_rad + kDq;
  const Eigen::Vector3d ahead = PoseAt(crane, q, state_.time_s).tip_world_m;
  q[crane::kSlew] = slew_before_rad - kDq;
  const Eigen::Vector3d behind = PoseAt(crane, q, state_.time_s).tip_world_m;
  const double torque_n_m = force_n.dot(ahead - behind) / (2.0 * kDq);
  const crane::AxisLimits& limits = scenario_.cranes[crane].crane.axes[crane::kSlew];
  const double rate = std::clamp(torque_n_m / residual, -limits.max_speed, limits.max_speed);
  double& slew = c.joints.position[crane::kSlew];
  slew = std::clamp(slew_before_rad + rate * dt_s, limits.min, limits.max);
  c.joints.velocity[crane::kSlew] = (slew == limits.min || slew == limits.max) ? 0.0 : rate;
}

bool Simulation::SettlementRotation(int crane, double time_s, Eigen::Matrix3d* r) const {
  // The whole crane turns about horizontal axes through its slew axis at ground level: each
  // settlement's tilt about its own axis, composed in the order they were added.
  *r = Eigen::Matrix3d::Identity();
  bool tilted = false;
  for (const Fault& f : state_.faults) {
    if (f.kind != FaultKind::kGroundSettlement || f.crane != crane) continue;
    const double tilt_rad = SettlementTilt_rad(f, time_s);
    if (tilt_rad == 0.0) continue;
    const Eigen::Vector3d axis(std::cos(f.values[2]), std::sin(f.values[2]), 0.0);
    *r = Eigen::AngleAxisd(tilt_rad, axis).toRotationMatrix() * *r;
    tilted = true;
  }
  return tilted;
}

Eigen::Vector3d Simulation::UntiltedPoint(int crane, const Eigen::Vector3d& world_m, double time_s) const {
  Eigen::Matrix3d r;
  if (!SettlementRotation(crane, time_s, &r)) return world_m;
  const Eigen::Vector3d pivot = crane::ComputeBoomPose(scenario_.cranes[crane].crane.geometry,
                                                       state_.cranes[crane].joints.position)
                                    .slew_axis_world_m;
  return pivot + r.transpose() * (world_m - pivot);
}

crane::BoomPose Simulation::PoseAt(int crane, const std::array<double, crane::kAxisCount>& q, double time_s) const {
  crane::BoomPose pose = crane::ComputeBoomPose(scenario_.cranes[crane].crane.geometry, q);
  Eigen::Matrix3d r;
  if (!SettlementRotation(crane, time_s, &r)) return pose;
  const Eigen::Vector3d pivot = pose.slew_axis_world_m;
  auto turn = [&](Eigen::Matrix4d* t) {
    t->block<3, 3>(0, 0) = r * t->block<3, 3>(0, 0);
    t->block<3, 1>(0, 3) = pivot + r * (t->block<3, 1>(0, 3) - pivot);
  };
  turn(&pose.world_T_tip);
  turn(&pose.world_T_foot);
  pose.tip_world_m = pivot + r * (pose.tip_world_m - pivot);
  pose.foot_world_m = pivot + r * (pose.foot_world_m - pivot);
  const Eigen::Vector3d boom = pose.tip_world_m - pose.foot_world_m;
  pose.boom_angle_rad = std::atan2(boom.z(), boom.head<2>().norm());
  pose.working_radius_m = (pose.tip_world_m - pivot).head<2>().norm();
  return pose;
}

void Simulation::UpdateClearances(bool record) {
  // Every clearance_every_ steps (scenario clearance.period_s); always when not recording (a
  // new or restored state).
  if (record && state_.step % clearance_every_ != 0) return;
  for (int i = 0; i < crane_count(); ++i) boom_lines_[i] = {readings_[i].boom.foot_world_m, readings_[i].boom.tip_world_m};
  clearance_->Update(*suspension_, boom_lines_);
  if (!record) return;
  const std::vector<Clearance>& now = clearance_->clearances();
  for (size_t p = 0; p < now.size(); ++p) {
    ClearanceRecord& least = state_.clearance_least[p];
    if (now[p].obstacle != ObstacleKind::kNone && now[p].distance_m < least.least.distance_m) {
      least.least = now[p];
      least.time_s = state_.time_s;
    }
  }
}

int Simulation::CraneIndex(const std::string& name) const {
  for (int i = 0; i < crane_count(); ++i) {
    if (scenario_.cranes[i].crane.name == name) return i;
  }
  return -1;
}

std::vector<std::string> Simulation::crane_names() const {
  std::vector<std::string> names;
  for (const CraneSetup& s : scenario_.cranes) names.push_back(s.crane.name);
  return names;
}

void Simulation::SetCommand(int crane, const crane::OperatorCommand& command) {
  CraneControl& c = state_.cranes.at(crane);
  crane::OperatorCommand clean;
  clean.travel_forward = crane::SanitizeRate(command.travel_forward, &c.command_stats);
  clean.slew_left = crane::SanitizeRate(command.slew_left, &c.command_stats);
  clean.boom_up = crane::SanitizeRate(command.boom_up, &c.command_stats);
  clean.hoist_up = crane::SanitizeRate(command.hoist_up, &c.command_stats);
  c.command = clean;
}

void Simulation::SetHeld(int crane, bool held) { state_.cranes.at(crane).held = held; }

void Simulation::SetEStop(int crane, bool e_stop) {
  CraneControl& c = state_.cranes.at(crane);
  c.e_stop = e_stop;
  if (e_stop) crane::AxisController::StopNow(&c.joints);
}

bool Simulation::Tie(int crane) {
  const bool ok = suspension_->Tie(crane, kTieTolerance_m);
  readings_[crane].tied_slings = suspension_->TiedSlings(crane);
  return ok;
}

bool Simulation::Release(int crane) {
  // Fails closed: a share that is not a number (a diverged solver) refuses the release too.
  if (!(SlingShareOfLoad(crane) <= scenario_.safety.release_max_load_share)) return false;
  suspension_->Release(crane);
  state_.stats[crane].released_at_s = state_.time_s;
  readings_[crane].tied_slings = 0;
  return true;
}

bool Simulation::Step() {
  if (state_.stopped) return false;
  const double dt = scenario_.sim.dt_s;
  for (int i = 0; i < crane_count(); ++i) {
    CraneControl& c = state_.cranes[i];
    std::array<double, crane::kAxisCount> rates{};
    if (!c.held && !c.e_stop) rates = crane::ToAxisRates(c.command, &c.command_stats);
    const double travel_before = c.joints.position[crane::kTravel];
    const double rope_before_m = c.joints.position[crane::kHoist];
    const double slew_before_rad = c.joints.position[crane::kSlew];
    if (c.e_stop || FaultActive(FaultKind::kEngineStall, i)) {
      crane::AxisController::StopNow(&c.joints);
    } else {
      controllers_[i].Step(&c.joints, rates, readings_[i].lmi.blocked_mask, dt);
    }
    state_.stats[i].travel_distance_m += std::abs(c.joints.position[crane::kTravel] - travel_before);
    ApplyBrakeSlip(i, rope_before_m, dt);
    ApplySlewDrift(i, slew_before_rad, dt);
    const auto pose = PoseAt(i, c.joints.position, state_.time_s + dt);
    suspension_->SetTipMotion(i, pose.tip_world_m, dt);
    suspension_->SetBoomLine(i, pose.foot_world_m, pose.tip_world_m);
    suspension_->SetRopeLength(i, c.joints.position[crane::kHoist]);
  }
  suspension_->SetWind(WindAt(state_.time_s));
  // A non-finite body would trip ODE's own assertions inside the step: check first.
  if (!suspension_->AllFinite()) {
    state_.stopped = true;
    state_.stop_reason = "numerical guard: non-finite body state at t = " + std::to_string(state_.time_s) + " s";
    return false;
  }
  // The energy ledger watches the elastic model only (the rigid rope hoists through its joints'
  // error correction, work the ledger cannot see).
  const bool ledger = scenario_.sim.elastic_rope;
  const double energy_before_j = ledger ? suspension_->MechanicalEnergy_j() : 0.0;
  try {
    suspension_->Step(dt, state_.time_s, state_.step);
  } catch (const OdeError& e) {
    state_.stopped = true;
    state_.stop_reason = std::string("numerical guard: ") + e.what() + " at t = " + std::to_string(state_.time_s) + " s";
    return false;
  }
  state_.time_s = static_cast<double>(state_.step + 1) * dt;  // no drift from repeated adds
  ++state_.step;
  for (size_t i = 0; i < readings_.size(); ++i) {
    blocking_before_[i] = readings_[i].lmi.state == crane::LmiState::kBlocking;
  }
  UpdateReadings(true);
  UpdateStats();
  UpdateClearances(true);
  if (ledger) CheckEnergy(energy_before_j);
  if (state_.stopped) return false;

  const double error = suspension_->MaxJointError_m();
  state_.max_joint_error_m = std::max(state_.max_joint_error_m, std::isfinite(error) ? error : 1e9);
  if (!suspension_->AllFinite() || !std::isfinite(error)) {
    state_.stopped = true;
    state_.stop_reason = "numerical guard: non-finite body state at t = " + std::to_string(state_.time_s) + " s";
  } else if (error > scenario_.sim.guard_joint_error_m) {
    state_.stopped = true;
    char text[160];
    std::snprintf(text, sizeof text, "numerical guard: joint separated by %.4f m (limit %.4f m) at t = %.3f s",
                  error, scenario_.sim.guard_joint_error_m, state_.time_s);
    state_.stop_reason = text;
  }
  return !state_.stopped;
}

void Simulation::CheckEnergy(double energy_before_j) {
  const double after = suspension_->MechanicalEnergy_j();
  state_.energy_unexplained_j += after - energy_before_j - suspension_->last_step_input_work_j();
  state_.energy_unexplained_min_j = std::min(state_.energy_unexplained_min_j, state_.energy_unexplained_j);
  const double rise = state_.energy_unexplained_j - state_.energy_unexplained_min_j;
  state_.max_energy_rise_j = std::max(state_.max_energy_rise_j, std::isfinite(rise) ? rise : 1e300);
  if (!(rise <= scenario_.sim.guard_energy_rise_j)) {
    state_.stopped = true;
    char text[200];
    std::snprintf(text, sizeof text,
                  "numerical guard: mechanical energy rose by %.0f kJ that no input explains (limit %.0f kJ) at "
                  "t = %.3f s",
                  rise / 1000.0, scenario_.sim.guard_energy_rise_j / 1000.0, state_.time_s);
    state_.stop_reason = text;
  }
}

void Simulation::UpdateReadings(bool push_hook_load) {
  // A tandem lift: every crane has slings on the load. Then the scenario may enforce the tandem
  // rule as an LMI block.
  bool tandem = crane_count() > 1;
  for (int i = 0; i < crane_count(); ++i) tandem = tandem && suspension_->TiedSlings(i) > 0;
  const bool enforce_tandem = tandem && scenario_.safety.tandem_block;
  for (int i = 0; i < crane_count(); ++i) {
    const CraneSetup& setup = scenario_.cranes[i];
    CraneReadings& r = readings_[i];
    r.boom = PoseAt(i, state_.cranes[i].joints.position, state_.time_s);
    r.hook_world_m = suspension_->Position_m(suspension_->rig(i).hook);
    r.hook_load_n = suspension_->TopTension_n(i);
    const Eigen::Vector3d line = r.boom.tip_world_m - r.hook_world_m;
    r.cable_angle_rad = std::atan2(line.head<2>().norm(), line.z());
    crane::LmiMemory& memory = state_.lmi[i];
    if (push_hook_load) crane::PushHookLoad(r.hook_load_n, &memory.window);
    // The LMI works in the crane's own frame (joints, no inclinometer): under ground settlement
    // it sees the hook where it hangs relative to the tilted crane.
    const Eigen::Vector3d hook_in_crane_m = UntiltedPoint(i, r.hook_world_m, state_.time_s);
    r.lmi = crane::EvaluateLmi(setup.crane, charts_[i], state_.cranes[i].joints.position, r.hook_load_n, hook_in_crane_m,
                               scenario_.sim.gravity_m_s2, enforce_tandem, &memory);
    r.tied_slings = suspension_->TiedSlings(i);
  }
}

void Simulation::UpdateStats() {
  const double dt = scenario_.sim.dt_s;
  for (int i = 0; i < crane_count(); ++i) {
    const CraneReadings& r = readings_[i];
    CraneStats& s = state_.stats[i];
    if (r.hook_load_n > s.max_hook_load_n) {
      s.max_hook_load_n = r.hook_load_n;
      s.max_hook_load_time_s = state_.time_s;
    }
    if (r.lmi.filtered_hook_load_n > s.max_filtered_hook_load_n) {
      s.max_filtered_hook_load_n = r.lmi.filtered_hook_load_n;
      s.max_filtered_hook_load_time_s = state_.time_s;
    }
    s.max_capacity_pct = std::max(s.max_capacity_pct, r.lmi.capacity_pct);
    if (r.lmi.rated) {
      s.max_rated_capacity_pct = std::max(s.max_rated_capacity_pct, r.lmi.capacity_pct);
      s.max_filtered_capacity_pct = std::max(s.max_filtered_capacity_pct, r.lmi.filtered_capacity_pct);
    } else {
      s.lmi_not_rated_s += dt;
    }
    if (r.lmi.state == crane::LmiState::kWarning) s.lmi_warning_s += dt;
    if (r.lmi.state == crane::LmiState::kBlocking) {
      s.lmi_blocked_s += dt;
      if (s.lmi_first_block_s < 0.0) s.lmi_first_block_s = state_.time_s;
    }
    if ((r.lmi.state == crane::LmiState::kBlocking) != (blocking_before_[i] != 0)) ++s.lmi_block_switches;
    if (!r.lmi.tandem_ok && r.tied_slings > 0) s.tandem_exceeded_s += dt;
    if (r.tied_slings > 0) s.max_cable_angle_rad = std::max(s.max_cable_angle_rad, r.cable_angle_rad);
    s.min_working_radius_m = std::min(s.min_working_radius_m, r.boom.working_radius_m);
    s.max_working_radius_m = std::max(s.max_working_radius_m, r.boom.working_radius_m);
  }
}

double Simulation::load_clearance_m() const {
  // Lowest point of a cylinder: the lower end's centre minus the radius times the horizontal
  // component of the end disc.
  const LoadParams& p = scenario_.load;
  const Eigen::Matrix3d r = suspension_->Rotation(suspension_->load());
  const Eigen::Vector3d axis = r.col(2);
  const Eigen::Vector3d center = load_cog_world_m() - r * p.cog_load_m;
  const double half = 0.5 * p.length_m, radius = 0.5 * p.diameter_m;
  const double end_low = std::min(center.z() + half * axis.z(), center.z() - half * axis.z());
  const double disc = radius * std::sqrt(std::max(0.0, 1.0 - axis.z() * axis.z()));
  return end_low - disc;
}

double Simulation::load_speed_m_s() const {
  const dReal* v = dBodyGetLinearVel(suspension_->load());
  return Eigen::Vector3d(v[0], v[1], v[2]).norm();
}

double Simulation::load_supported_fraction() const {
  double slings_up_n = 0.0;
  for (int c = 0; c < crane_count(); ++c) {
    for (size_t s = 0; s < suspension_->rig(c).slings.size(); ++s) {
      slings_up_n += suspension_->SlingForceOnLoad_n(c, static_cast<int>(s)).z();
    }
  }
  return std::clamp(1.0 - slings_up_n / load_weight_n(), 0.0, 1.0);
}

double Simulation::SlingShareOfLoad(int crane) const {
  // Tension magnitudes, not their vertical parts: a sling pulling sideways on the load (a tail
  // sling at a flat angle) still holds it, and releasing it lets the load swing.
  double tension_n = 0.0;
  for (size_t s = 0; s < suspension_->rig(crane).slings.size(); ++s) {
    tension_n += suspension_->SlingForceOnLoad_n(crane, static_cast<int>(s)).norm();
  }
  return tension_n / load_weight_n();
}

Eigen::Vector3d Simulation::load_bottom_center_world_m() const {
  const LoadParams& p = scenario_.load;
  const Eigen::Matrix3d r = suspension_->Rotation(suspension_->load());
  return load_cog_world_m() + r * (Eigen::Vector3d(0, 0, -0.5 * p.length_m) - p.cog_load_m);
}

SimState Simulation::Save() const {
  SimState s = state_;
  s.bodies = suspension_->SaveBodies();
  s.sling_lengths_m.clear();
  s.slings_tied.clear();
  for (int i = 0; i < crane_count(); ++i) {
    s.sling_lengths_m.push_back(suspension_->SlingLengths(i));
    s.slings_tied.push_back(suspension_->SlingsTied(i));
  }
  s.events_seen = suspension_->contacts().events_seen();
  s.clash_count = suspension_->contacts().clash_count();
  return s;
}

void Simulation::Restore(const SimState& state) {
  bool same_lmi = state.lmi.size() == state_.lmi.size();
  for (size_t i = 0; same_lmi && i < state.lmi.size(); ++i) {
    same_lmi = state.lmi[i].window.samples_n.size() == state_.lmi[i].window.samples_n.size();
  }
  if (state.cranes.size() != state_.cranes.size() || state.bodies.size() != suspension_->SaveBodies().size() ||
      !same_lmi) {
    throw std::invalid_argument("Simulation::Restore: snapshot is of another scenario");
  }
  state_ = state;
  for (int i = 0; i < crane_count(); ++i) {
    suspension_->SetRopeLength(i, state.cranes[i].joints.position[crane::kHoist]);
    const auto pose = PoseAt(i, state.cranes[i].joints.position, state.time_s);
    suspension_->SetBoomLine(i, pose.foot_world_m, pose.tip_world_m);
  }
  suspension_->RestoreBodies(state.bodies);
  for (int i = 0; i < crane_count(); ++i) {
    suspension_->RestoreSlings(i, state.sling_lengths_m[i], state.slings_tied[i]);
  }
  suspension_->contacts().TruncateEvents(state.events_seen, state.clash_count);
  // The window and the latches came back with the state; the latch update is idempotent, so
  // re-reading them here leaves them as saved.
  UpdateReadings(false);
  UpdateClearances(false);
}

uint64_t Simulation::StateHash() const {
  Fnv1a h;
  h.Add(state_.time_s);
  h.Add(state_.step);
  for (int i = 0; i < crane_count(); ++i) {
    const CraneControl& c = state_.cranes[i];
    for (double v : c.joints.position) h.Add(v);
    for (double v : c.joints.velocity) h.Add(v);
    h.Add(static_cast<int64_t>(c.held) | static_cast<int64_t>(c.e_stop) << 1 | static_cast<int64_t>(c.brake_slipping) << 2 |
          static_cast<int64_t>(c.slew_drifting) << 3);
    for (bool t : suspension_->SlingsTied(i)) h.Add(static_cast<int64_t>(t));
    for (double l : suspension_->SlingLengths(i)) h.Add(l);
    const crane::LmiMemory& m = state_.lmi[i];
    h.Add(m.window.samples_n.data(), sizeof(double) * m.window.samples_n.size());
    h.Add(static_cast<int64_t>(m.window.next));
    h.Add(m.window.sum_n);
    h.Add(static_cast<int64_t>(m.window.primed) | static_cast<int64_t>(m.overload_latched) << 1 |
          static_cast<int64_t>(m.tandem_latched) << 2 | static_cast<int64_t>(m.warning_latched) << 3);
  }
  for (const Fault& f : state_.faults) {
    h.Add(static_cast<int64_t>(f.kind) | static_cast<int64_t>(f.crane + 1) << 8);
    h.Add(f.start_s);
    h.Add(f.duration_s);
    h.Add(f.values.data(), sizeof(double) * f.values.size());
    h.Add(f.period_s);
    h.Add(f.cleared_at_s);
  }
  for (const BodyState& b : suspension_->SaveBodies()) {
    h.Add(b.position.data(), sizeof(double) * 3);
    h.Add(b.quaternion.data(), sizeof(double) * 4);
    h.Add(b.linear_velocity.data(), sizeof(double) * 3);
    h.Add(b.angular_velocity.data(), sizeof(double) * 3);
  }
  return h.value();
}

std::string Simulation::HashHex(uint64_t hash) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

}  // namespace rig::physics
