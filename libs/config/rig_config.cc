#include "config/rig_config.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "config/scenario_rules.h"

namespace rig::config {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kBig = 1e6;

void ReadGeometry(MapReader m, crane::CraneGeometry* g) {
  double theta1_deg = g->theta1_rad / kDeg;
  m.Number("x0_m", &g->x0_m, -kBig, kBig, true);
  m.Number("y0_m", &g->y0_m, -kBig, kBig, true);
  m.Number("z0_m", &g->z0_m, -1000, 1000);
  m.Number("theta1_deg", &theta1_deg, -360, 360);
  m.Number("d1_m", &g->d1_m, 0, 50);
  m.Number("a2_m", &g->a2_m, -20, 20);
  m.Number("d3_m", &g->d3_m, -20, 20);
  m.Number("boom_length_m", &g->d4_m, 1, 300, true);
  m.Number("track_length_m", &g->track_length_m, 0.5, 50);
  m.Number("track_gauge_m", &g->track_gauge_m, 0.5, 30);
  g->theta1_rad = theta1_deg * kDeg;
  m.Finish();
}

void ReadAxis(MapReader m, const std::string& unit, double scale, crane::AxisLimits* a) {
  double lo = a->min / scale, hi = a->max / scale, v = a->max_speed / scale, acc = a->max_accel / scale;
  m.Number("min_" + unit, &lo, -kBig, kBig, true);
  m.Number("max_" + unit, &hi, -kBig, kBig, true);
  m.Number("max_speed_" + unit + "_s", &v, 1e-6, 100, true);
  m.Number("max_accel_" + unit + "_s2", &acc, 1e-6, 100, true);
  if (hi <= lo) m.Fail("max_" + unit, "must be greater than min_" + unit);
  *a = {lo * scale, hi * scale, v * scale, acc * scale};
  m.Finish();
}

void ReadLuff(MapReader m, crane::AxisLimits* a) {
  // Boom angle above the horizontal at the UI edge; theta3 = 90 deg - boom angle inside.
  double lo = 30, hi = 85, v = 1, acc = 1;
  m.Number("min_boom_angle_deg", &lo, 0, 90, true);
  m.Number("max_boom_angle_deg", &hi, 0, 90, true);
  m.Number("max_speed_deg_s", &v, 1e-6, 30, true);
  m.Number("max_accel_deg_s2", &acc, 1e-6, 30, true);
  if (hi <= lo) m.Fail("max_boom_angle_deg", "must be greater than min_boom_angle_deg");
  *a = {(90 - hi) * kDeg, (90 - lo) * kDeg, v * kDeg, acc * kDeg};
  m.Finish();
}

void ReadLoadChart(MapReader* m, std::vector<crane::LoadChartPoint>* out) {
  YAML::Node chart = m->Raw("load_chart_t");
  if (!chart.IsDefined() || !chart.IsSequence() || chart.size() < 2) {
    m->Fail("load_chart_t", "expected a list of at least 2 [radius_m, capacity_t] pairs");
  }
  out->clear();
  for (size_t i = 0; i < chart.size(); ++i) {
    if (!chart[i].IsSequence() || chart[i].size() != 2) {
      m->Fail("load_chart_t", "entry " + std::to_string(i) + " is not a [radius_m, capacity_t] pair");
    }
    double r = 0, t = 0;
    try {
      r = chart[i][0].as<double>();
      t = chart[i][1].as<double>();
    } catch (const YAML::Exception&) {
      m->Fail("load_chart_t", "entry " + std::to_string(i) + " is not numeric");
    }
    if (!(r >= 0 && r < 500) || !(t > 0 && t < 1e5)) {
      m->Fail("load_chart_t",
              "entry " + std::to_string(i) + ": radius must be in [0, 500) m and capacity in (0, 1e5) t");
    }
    out->push_back({r, t * 1000.0});
  }
  CheckLoadChart(*m, *out);
}

// Each release defaults to kDefaultLmiReleaseBand_pct below its threshold, so that moving a
// threshold alone keeps a valid pair.
constexpr double kDefaultLmiReleaseBand_pct = 3.0;

void ReadLmi(MapReader lmi, crane::CraneParams* c) {
  double warn = c->lmi_warn_fraction * 100, block = c->lmi_block_fraction * 100;
  lmi.Number("warn_pct", &warn, 10, 200);
  lmi.Number("block_pct", &block, 10, 200);
  double warn_release = warn - kDefaultLmiReleaseBand_pct, release = block - kDefaultLmiReleaseBand_pct;
  lmi.Number("warn_release_pct", &warn_release, 5, 200);
  lmi.Number("release_pct", &release, 5, 200);
  lmi.Number("filter_window_s", &c->lmi_filter_window_s, 0.0, 10.0);
  lmi.Number("tandem_factor", &c->tandem_factor, 1.0, 3.0);
  if (block < warn) lmi.Fail("block_pct", "must not be below warn_pct");
  if (!(release < block)) {
    lmi.Fail("release_pct", "must be below block_pct (" + FormatNumber(block) + "): the block clears below it");
  }
  if (!(warn_release < warn)) {
    lmi.Fail("warn_release_pct", "must be below warn_pct (" + FormatNumber(warn) + "): the warning clears below it");
  }
  c->lmi_warn_fraction = warn / 100;
  c->lmi_block_fraction = block / 100;
  c->lmi_warn_release_fraction = warn_release / 100;
  c->lmi_release_fraction = release / 100;
  lmi.Finish();
}

void ReadRigging(MapReader rig, const physics::LoadParams& load, physics::RiggingParams* r) {
  rig.Vector3("hook_block_size_m", &r->hook_block_size_m, 0.05, 10);
  rig.Number("spreader_length_m", &r->spreader_length_m, 0, 30);
  rig.Number("spreader_mass_kg", &r->spreader_mass_kg, 0, 1e5);
  rig.Number("spreader_section_m", &r->spreader_section_m, 0.05, 5);
  rig.Number("sling_length_m", &r->sling_length_m, 0.2, 50, true);
  rig.Number("sling_ea_n", &r->sling_ea_n, 1e5, 1e11);
  rig.Number("sling_damping_s", &r->sling_damping_s, 0, 1);
  rig.Number("sling_radius_m", &r->sling_radius_m, 0.005, 0.5);
  rig.StringList("lugs", &r->lugs, true);
  CheckRiggingLugs(rig, r->lugs, load);
  if (r->spreader_length_m > 0 && r->spreader_mass_kg <= 0) {
    rig.Fail("spreader_mass_kg", "must be > 0 with a spreader bar");
  }
  rig.Finish();
}

// Travel defaults to 0, the other joints to "auto" (NaN). The axis limits are checked by
// CheckInitialJoints, for given and resolved values alike.
void ReadInitial(MapReader* crane_map, std::array<double, crane::kAxisCount>* q) {
  q->fill(std::numeric_limits<double>::quiet_NaN());
  (*q)[crane::kTravel] = 0.0;
  if (!crane_map->Has("initial")) return;
  MapReader init = crane_map->Map("initial");
  double slew = (*q)[crane::kSlew], boom = (*q)[crane::kLuff];
  init.Number("travel_m", &(*q)[crane::kTravel], -kBig, kBig);
  init.NumberOrAuto("slew_deg", &slew, -360, 360);
  init.NumberOrAuto("boom_angle_deg", &boom, 0, 90);
  init.NumberOrAuto("rope_length_m", &(*q)[crane::kHoist], 0, kBig);
  (*q)[crane::kSlew] = slew * kDeg;
  (*q)[crane::kLuff] = (90 - boom) * kDeg;  // NaN stays NaN
  init.Finish();
}

void ReadRope(MapReader m, physics::RopeParams* p) {
  m.Number("wire_ea_n", &p->wire_ea_n, 1e5, 1e10);
  m.Integer("falls", &p->falls, 1, 40);
  m.Number("damping_s", &p->damping_s, 0, 1);
  m.Number("drag_diameter_m", &p->drag_diameter_m, 0, 5);
  m.Number("drag_coefficient", &p->drag_coefficient, 0, 5);
  m.Number("radius_m", &p->radius_m, 0.005, 1);
  m.Finish();
}

void ReadCrane(MapReader m, const physics::LoadParams& load, physics::CraneSetup* setup) {
  crane::CraneParams& c = setup->crane;
  m.String("name", &c.name, true);
  ReadGeometry(m.Map("geometry"), &c.geometry);
  MapReader axes = m.Map("axes");
  ReadAxis(axes.Map("travel"), "m", 1.0, &c.axes[crane::kTravel]);
  ReadAxis(axes.Map("slew"), "deg", kDeg, &c.axes[crane::kSlew]);
  ReadLuff(axes.Map("luff"), &c.axes[crane::kLuff]);
  ReadAxis(axes.Map("hoist"), "m", 1.0, &c.axes[crane::kHoist]);
  axes.Finish();
  m.Number("hook_block_mass_kg", &c.hook_block_mass_kg, 1, 1e5, true);
  m.Number("rope_mass_kg_per_m", &c.rope_mass_kg_per_m, 0.0, 1000, true);
  ReadLoadChart(&m, &c.load_chart);
  if (m.Has("lmi")) ReadLmi(m.Map("lmi"), &c);
  ReadRigging(m.Map("rigging"), load, &setup->rigging);
  if (m.Has("rope")) ReadRope(m.Map("rope"), &setup->rope);
  ReadInitial(&m, &setup->initial_joints);
  m.Finish();
}

void ReadBox(MapReader m, physics::BoxSite* box) {
  m.Vector3("center_m", &box->center_m, -kBig, kBig, true);
  m.Vector3("size_m", &box->size_m, 0.01, 1000, true);
  m.Finish();
}

void ReadSim(MapReader sim, physics::SimParams* p) {
  sim.Number("dt_s", &p->dt_s, 1e-5, 0.02);
  sim.Number("gravity_m_s2", &p->gravity_m_s2, 0, 20);
  sim.Integer("rope_pieces", &p->rope_pieces, 1, 100);
  std::string model = p->elastic_rope ? "elastic" : "rigid";
  sim.String("rope_model", &model);
  if (model != "elastic" && model != "rigid") {
    sim.Fail("rope_model", "unknown rope model '" + model + "' (allowed: elastic, rigid)");
  }
  p->elastic_rope = model == "elastic";
  sim.Number("erp", &p->erp, 0, 1);
  sim.Number("cfm", &p->cfm, 0, 1);
  sim.Number("contact_mu", &p->contact_mu, 0, 10);
  sim.Number("contact_erp", &p->contact_erp, 0, 1);
  sim.Number("contact_cfm", &p->contact_cfm, 0, 1);
  sim.Integer("max_contacts_per_pair", &p->max_contacts_per_pair, 1, 16);
  sim.Number("guard_joint_error_m", &p->guard_joint_error_m, 1e-4, 10);
  sim.Number("guard_energy_rise_j", &p->guard_energy_rise_j, 1.0, 1e12);
  sim.Number("rope_damping_n_s_m", &p->rope_damping_n_s_m, 0, 1e5);
  sim.Finish();
}

void ReadSafety(MapReader m, physics::SafetyParams* p) {
  m.Bool("e_stop_holds_shared_load", &p->e_stop_holds_shared_load);
  m.Number("release_max_load_share", &p->release_max_load_share, 0.0, 1.0);
  m.Bool("tandem_block", &p->tandem_block);
  m.Finish();
}

void ReadClearance(MapReader m, physics::ClearanceParams* p) {
  m.Number("watch_m", &p->watch_m, 1.0, 200.0);
  m.Number("warning_m", &p->warning_m, 0.1, 200.0);
  m.Number("alarm_m", &p->alarm_m, 0.05, 200.0);
  m.Number("period_s", &p->period_s, 0.0, 1.0);
  // The thresholds nest: alarm_m <= warning_m <= watch_m.
  if (p->warning_m > p->watch_m) m.Fail("warning_m", "must not exceed watch_m");
  if (p->alarm_m > p->warning_m) m.Fail("alarm_m", "must not exceed warning_m");
  m.Finish();
}

void ReadWind(MapReader w, physics::WindParams* p) {
  double dir = 0;
  w.Number("speed_m_s", &p->speed_m_s, 0, 60);
  w.Number("direction_deg", &dir, -360, 360);
  w.Number("air_density_kg_m3", &p->air_density_kg_m3, 0.5, 2);
  p->direction_rad = dir * kDeg;
  w.Finish();
}

void ReadLoad(MapReader l, physics::LoadParams* p) {
  double heading = 0, tilt = 0;
  l.String("name", &p->name);
  l.Number("mass_kg", &p->mass_kg, 1, 1e7, true);
  l.Number("length_m", &p->length_m, 0.1, 200, true);
  l.Number("diameter_m", &p->diameter_m, 0.05, 50, true);
  l.Vector3("cog_m", &p->cog_load_m, -100, 100);
  CheckCentreOfMass(l, *p);
  l.Vector3("position_m", &p->initial_position_m, -kBig, kBig, true);
  l.Number("heading_deg", &heading, -360, 360);
  l.Number("tilt_deg", &tilt, -90, 90);
  l.Number("drag_coefficient", &p->drag_coefficient, 0, 5);
  p->initial_heading_rad = heading * kDeg;
  p->initial_tilt_rad = tilt * kDeg;
  const std::vector<MapReader> lugs = l.MapList("lugs", true);
  for (MapReader lug : lugs) {
    physics::Lug item;
    lug.String("name", &item.name, true);
    lug.Vector3("position_m", &item.position_load_m, -100, 100, true);
    lug.Finish();
    p->lugs.push_back(item);
  }
  CheckLoadLugs(lugs, *p);
  l.Finish();
}

// The scene path relative to the scenario file, checked to be a readable file.
std::string ReadScenePath(MapReader* m, const std::string& scenario_path) {
  std::string scene;
  m->String("scene", &scene);
  if (scene.empty()) return scene;
  namespace fs = std::filesystem;
  fs::path full = scene;
  if (full.is_relative()) full = fs::path(scenario_path).parent_path() / full;
  std::string normal = full.lexically_normal().string();
  const std::string reason = UnreadableFileReason(normal);
  if (!reason.empty()) m->Fail("scene", "scene file '" + normal + "' is not a readable file (" + reason + ")");
  return normal;
}

// Fills the "auto" initial joints of one crane, so that a crane that cannot reach its lugs is
// named with its line. physics::ResolveInitialJoints treats every crane on its own; it is given
// a copy of the scenario with only this crane.
void ResolveCraneJoints(const MapReader& crane_map, const physics::Scenario& s, physics::CraneSetup* setup) {
  physics::Scenario one = s;
  one.cranes = {*setup};
  try {
    physics::ResolveInitialJoints(&one);
  } catch (const std::invalid_argument& e) {
    crane_map.Fail("initial", std::string(e.what()) + "; the 'auto' initial joints cannot be resolved");
  }
  *setup = one.cranes.front();
}

}  // namespace

physics::SteelFrameParams LoadSteelFrame(const std::string& path) {
  MapReader root(LoadYamlFile(path), path, "");
  MapReader f = root.Map("steel_frame");
  physics::SteelFrameParams p;
  f.Vector3("origin_m", &p.origin_m, -kBig, kBig);
  f.Integer("bays_x", &p.bays_x, 1, 1000, true);
  f.Integer("bays_y", &p.bays_y, 1, 1000, true);
  f.Integer("storeys", &p.storeys, 1, 200, true);
  f.Number("bay_x_m", &p.bay_x_m, 1, 100);
  f.Number("bay_y_m", &p.bay_y_m, 1, 100);
  f.Number("storey_height_m", &p.storey_height_m, 1, 20);
  for (auto [key, section] : {std::pair{"column", &p.column}, std::pair{"beam", &p.beam}}) {
    if (!f.Has(key)) continue;
    MapReader s = f.Map(key);
    s.Number("depth_m", &section->depth_m, 0.05, 3);
    s.Number("width_m", &section->width_m, 0.05, 3);
    s.Finish();
  }
  // Any int here; the limit of a scene is CheckSceneSize's rule.
  f.Integer("element_count", &p.element_count, 0, std::numeric_limits<int>::max());
  CheckSceneSize(f, p);
  f.Finish();
  root.Finish();
  return p;
}

physics::Scenario LoadScenario(const std::string& path) {
  MapReader root(LoadYamlFile(path), path, "");
  MapReader m = root.Map("scenario");
  physics::Scenario s;
  s.source_file = path;
  m.String("name", &s.name);
  s.scene_file = ReadScenePath(&m, path);
  const bool has_sim = m.Has("sim");
  MapReader sim_map = has_sim ? m.Map("sim") : m;
  if (has_sim) ReadSim(sim_map, &s.sim);
  if (m.Has("wind")) ReadWind(m.Map("wind"), &s.wind);
  if (m.Has("safety")) ReadSafety(m.Map("safety"), &s.safety);
  if (m.Has("clearance")) ReadClearance(m.Map("clearance"), &s.clearance);
  ReadLoad(m.Map("load"), &s.load);
  for (const MapReader& box : m.MapList("saddles")) {
    s.saddles.emplace_back();
    ReadBox(box, &s.saddles.back());
  }
  ReadBox(m.Map("foundation"), &s.foundation);
  const std::vector<MapReader> cranes = m.MapList("cranes", true);
  if (cranes.empty() || cranes.size() > 2) m.Fail("cranes", "expected 1 or 2 cranes");
  for (const MapReader& c : cranes) {
    s.cranes.emplace_back();
    ReadCrane(c, s.load, &s.cranes.back());
  }
  CheckCraneNames(cranes, s.cranes);
  CheckStepResolvesRope(sim_map, has_sim ? "dt_s" : "sim", s);
  m.Finish();
  root.Finish();

  if (!s.scene_file.empty()) s.steel = physics::GenerateSteelFrame(LoadSteelFrame(s.scene_file));
  for (size_t i = 0; i < cranes.size(); ++i) {
    CheckInitialJoints(cranes[i], s.cranes[i]);  // the values given in the file
    ResolveCraneJoints(cranes[i], s, &s.cranes[i]);
    CheckInitialJoints(cranes[i], s.cranes[i]);  // and those resolved from "auto"
  }
  return s;
}

physics::Plan LoadPlan(const std::string& path, const physics::Scenario& scenario) {
  using physics::PlanAction;
  using physics::PlanCondition;
  MapReader root(LoadYamlFile(path), path, "");
  MapReader m = root.Map("plan");
  physics::Plan plan;
  plan.source_file = path;
  m.String("name", &plan.name);
  m.Number("end_time_s", &plan.end_time_s, 0, 1e6);
  double last_at = 0.0;
  for (MapReader st : m.MapList("steps", true)) {
    physics::PlanStep step;
    step.line = st.line();
    step.at_s = last_at;
    st.Number("at_s", &step.at_s, 0, 1e6);
    if (step.at_s < last_at) st.Fail("at_s", "steps must not go back in time");
    last_at = step.at_s;
    st.String("crane", &step.crane);
    if (!step.crane.empty()) {
      bool known = false;
      for (const auto& c : scenario.cranes) known |= c.crane.name == step.crane;
      if (!known) st.Fail("crane", "unknown crane '" + step.crane + "' (not in " + scenario.source_file + ")");
    }
    std::string action = "wait";
    st.String("action", &action);
    static const std::pair<const char*, PlanAction> kActions[] = {
        {"wait", PlanAction::kNone}, {"tie", PlanAction::kTie}, {"release", PlanAction::kRelease},
        {"drive", PlanAction::kDrive}, {"goto", PlanAction::kGoto}, {"keep_plumb", PlanAction::kKeepPlumb},
        {"keep_clearance", PlanAction::kKeepClearance}, {"stop", PlanAction::kStop}, {"end", PlanAction::kEnd},
        {"e_stop", PlanAction::kEStop}, {"e_stop_reset", PlanAction::kEStopReset}};
    bool found = false;
    for (const auto& [name, value] : kActions) {
      if (action == name) {
        step.action = value;
        found = true;
      }
    }
    if (!found) {
      st.Fail("action", "unknown action '" + action +
                            "' (allowed: wait, tie, release, drive, goto, keep_plumb, keep_clearance, stop, end, e_stop, "
                            "e_stop_reset)");
    }
    const bool needs_crane = step.action != PlanAction::kNone && step.action != PlanAction::kEnd;
    if (needs_crane && step.crane.empty()) st.Fail("crane", "action '" + action + "' needs a crane");
    st.Number("max_rate", &step.max_rate, 0.0, 1.0);
    st.Number("ramp_s", &step.ramp_s, 0.0, 120.0);
    if (step.action == PlanAction::kDrive) {
      st.Number("travel_forward", &step.sticks.travel_forward, -1, 1);
      st.Number("slew_left", &step.sticks.slew_left, -1, 1);
      st.Number("boom_up", &step.sticks.boom_up, -1, 1);
      st.Number("hoist_up", &step.sticks.hoist_up, -1, 1);
    }
    if (step.action == PlanAction::kGoto) {
      std::string axis;
      st.String("axis", &axis, true);
      const char* names[] = {"travel", "slew", "luff", "hoist"};
      step.axis = -1;
      for (int a = 0; a < crane::kAxisCount; ++a) {
        if (axis == names[a]) step.axis = a;
      }
      if (step.axis < 0) st.Fail("axis", "unknown axis '" + axis + "' (allowed: travel, slew, luff, hoist)");
      const bool angular = step.axis == crane::kSlew || step.axis == crane::kLuff;
      const std::string unit = step.axis == crane::kLuff ? "boom_angle_deg" : angular ? "deg" : "m";
      const std::string abs_key = step.axis == crane::kLuff ? "boom_angle_deg" : "target_" + unit;
      const std::string rel_key = step.axis == crane::kLuff ? "delta_boom_angle_deg" : "delta_" + unit;
      const bool has_abs = st.Has(abs_key), has_rel = st.Has(rel_key);
      if (has_abs == has_rel) st.Fail(abs_key, "give exactly one of '" + abs_key + "' and '" + rel_key + "'");
      double v = 0;
      st.Number(has_abs ? abs_key : rel_key, &v, -kBig, kBig, true);
      step.relative = has_rel;
      if (step.axis == crane::kLuff) {
        // Boom angle up = theta3 down.
        step.target = has_abs ? (90 - v) * kDeg : -v * kDeg;
      } else {
        step.target = angular ? v * kDeg : v;
      }
      if (!step.relative) {
        size_t ci = 0;
        while (ci + 1 < scenario.cranes.size() && scenario.cranes[ci].crane.name != step.crane) ++ci;
        const auto& lim = scenario.cranes[ci].crane.axes[step.axis];
        if (step.target < lim.min - 1e-9 || step.target > lim.max + 1e-9) {
          st.Fail(abs_key, "target is outside the axis limits of crane '" + step.crane + "'");
        }
      }
    }
    if (step.action == PlanAction::kKeepClearance) st.Number("clearance_m", &step.clearance_m, 0, 100, true);
    if (step.action == PlanAction::kKeepPlumb) {
      step.target = std::numeric_limits<double>::quiet_NaN();
      if (st.Has("travel_m")) {
        size_t ci = 0;
        while (ci + 1 < scenario.cranes.size() && scenario.cranes[ci].crane.name != step.crane) ++ci;
        const auto& lim = scenario.cranes[ci].crane.axes[crane::kTravel];
        st.Number("travel_m", &step.target, lim.min, lim.max, true);
      }
    }
    std::string when;
    st.String("when", &when);
    if (!when.empty()) {
      static const std::pair<const char*, PlanCondition> kConditions[] = {
          {"reached", PlanCondition::kReached}, {"tilt_above_deg", PlanCondition::kTiltAbove},
          {"settled_below_m_s", PlanCondition::kSettled}, {"load_supported_above", PlanCondition::kLoadSupported}};
      found = false;
      for (const auto& [name, value] : kConditions) {
        if (when == name) {
          step.condition = value;
          found = true;
        }
      }
      if (!found) {
        st.Fail("when", "unknown condition '" + when +
                            "' (allowed: reached, tilt_above_deg, settled_below_m_s, load_supported_above)");
      }
      if (step.condition != PlanCondition::kReached) st.Number("value", &step.condition_value, -1e6, 1e6, true);
      st.Number("timeout_s", &step.timeout_s, 0, 1e6);
      step.hold_s = physics::DefaultHold_s(step.condition);
      st.Number("hold_s", &step.hold_s, 0, 1e4);
    }
    st.Finish();
    plan.steps.push_back(step);
  }
  m.Finish();
  root.Finish();
  return plan;
}

}  // namespace rig::config
