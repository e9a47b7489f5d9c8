#include "config/scenario_rules.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

namespace rig::config {
namespace {

constexpr double kDeg = M_PI / 180.0;
// Slack of the comparisons against axis limits: values converted from degrees in the file.
constexpr double kLimitTolerance = 1e-9;

std::string Tonnes(double kg) { return FormatNumber(kg / 1000.0) + " t"; }

std::string Metres(double m) { return FormatNumber(m) + " m"; }

std::string CylinderText(const physics::LoadParams& load) {
  return "cylinder " + Metres(load.diameter_m) + " diameter, " + Metres(load.length_m) +
         " long, load frame z along its axis";
}

// Distance (m) from p (load frame) to the surface of the load's solid cylinder: positive
// outside, negative inside (minus the depth below the nearest face).
double SignedDistanceToSurface_m(const Eigen::Vector3d& p, const physics::LoadParams& load) {
  const double radial = std::hypot(p.x(), p.y()) - 0.5 * load.diameter_m;
  const double axial = std::abs(p.z()) - 0.5 * load.length_m;
  if (radial <= 0.0 && axial <= 0.0) return std::max(radial, axial);
  return std::hypot(std::max(radial, 0.0), std::max(axial, 0.0));
}

std::string LugNames(const physics::LoadParams& load) {
  std::string names;
  for (const physics::Lug& lug : load.lugs) names += (names.empty() ? "" : ", ") + lug.name;
  return names;
}

// An axis value in the unit of the `initial:` keys: m, slew deg, boom angle deg above horizontal.
double InitialKeyValue(int axis, double value) {
  if (axis == crane::kSlew) return value / kDeg;
  if (axis == crane::kLuff) return 90.0 - value / kDeg;
  return value;
}

struct InitialKey {
  int axis;
  const char* key;   // under initial:
  const char* unit;  // of the key
};

constexpr InitialKey kInitialKeys[] = {{crane::kTravel, "travel_m", "m"},
                                       {crane::kSlew, "slew_deg", "deg"},
                                       {crane::kLuff, "boom_angle_deg", "deg"},
                                       {crane::kHoist, "rope_length_m", "m"}};

// What the file made of the joint, up to the rule: "value 20 deg is", "'auto' resolves to
// 76.0151 deg,", "the default 0 m is".
std::string InitialSource(MapReader* where, const std::string& key, const InitialKey& k, double shown) {
  const std::string value = FormatNumber(shown) + " " + k.unit;
  const YAML::Node given = where->Raw(key);
  if (given.IsDefined() && !(given.IsScalar() && given.Scalar() == "auto")) return "value " + value + " is";
  if (!given.IsDefined() && k.axis == crane::kTravel) return "the default " + value + " is";
  return "'auto' resolves to " + value + ",";
}

}  // namespace

void CheckLoadChart(const MapReader& crane_map, const std::vector<crane::LoadChartPoint>& chart) {
  for (size_t i = 1; i < chart.size(); ++i) {
    const crane::LoadChartPoint& before = chart[i - 1];
    const crane::LoadChartPoint& point = chart[i];
    const std::string entry = "entry " + std::to_string(i) + ": ";
    if (point.radius_m <= before.radius_m) {
      crane_map.Fail("load_chart_t", entry + "radii must increase strictly (" + Metres(point.radius_m) + " after " +
                                         Metres(before.radius_m) + ")");
    }
    if (point.capacity_kg > before.capacity_kg) {
      crane_map.Fail("load_chart_t", entry + "capacity " + Tonnes(point.capacity_kg) + " at " + Metres(point.radius_m) +
                                         " is above " + Tonnes(before.capacity_kg) + " at " + Metres(before.radius_m) +
                                         "; capacity must not increase as the radius increases");
    }
  }
}

void CheckRiggingLugs(const MapReader& rigging, const std::vector<std::string>& lugs, const physics::LoadParams& load) {
  if (lugs.empty() || lugs.size() > 2) rigging.Fail("lugs", "expected 1 or 2 lug names");
  for (size_t i = 0; i < lugs.size(); ++i) {
    const bool known =
        std::any_of(load.lugs.begin(), load.lugs.end(), [&](const physics::Lug& lug) { return lug.name == lugs[i]; });
    if (!known) {
      rigging.Fail("lugs", "unknown lug '" + lugs[i] +
                               "'; each must be one of the load's lugs (scenario.load.lugs: " + LugNames(load) + ")");
    }
    if (std::find(lugs.begin(), lugs.begin() + static_cast<std::ptrdiff_t>(i), lugs[i]) !=
        lugs.begin() + static_cast<std::ptrdiff_t>(i)) {
      rigging.Fail("lugs", "lug '" + lugs[i] + "' is listed twice; a crane's slings tie to different lugs");
    }
  }
}

void CheckCraneNames(const std::vector<MapReader>& cranes, const std::vector<physics::CraneSetup>& setups) {
  std::map<std::string, size_t> first;
  for (size_t i = 0; i < setups.size(); ++i) {
    const std::string& name = setups[i].crane.name;
    if (name.empty()) cranes[i].Fail("name", "the name is empty; every crane needs a non-empty name");
    // Messages carry "<crane>/<part>" names of at most 64 characters.
    if (name.size() > 32) cranes[i].Fail("name", "at most 32 characters (messages name its parts '" + name.substr(0, 8) + ".../hook')");
    const auto [it, fresh] = first.emplace(name, i);
    if (!fresh) {
      const MapReader& other = cranes[it->second];
      cranes[i].Fail("name", "crane name '" + name + "' is already used by " + other.KeyPath("name") + " at line " +
                                 std::to_string(other.KeyLine("name")) + "; crane names must be unique");
    }
  }
}

void CheckLoadLugs(const std::vector<MapReader>& lugs, const physics::LoadParams& load) {
  std::map<std::string, size_t> first;
  for (size_t i = 0; i < load.lugs.size(); ++i) {
    const physics::Lug& lug = load.lugs[i];
    if (lug.name.empty()) lugs[i].Fail("name", "the name is empty; every lug needs a non-empty name");
    const auto [it, fresh] = first.emplace(lug.name, i);
    if (!fresh) {
      const MapReader& other = lugs[it->second];
      lugs[i].Fail("name", "lug name '" + lug.name + "' is already used by " + other.KeyPath("name") + " at line " +
                               std::to_string(other.KeyLine("name")) + "; lug names must be unique");
    }
    const double distance_m = SignedDistanceToSurface_m(lug.position_load_m, load);
    if (std::abs(distance_m) > kMaxLugStandOff_m) {
      lugs[i].Fail("position_m", "lug '" + lug.name + "' is " + Metres(std::abs(distance_m)) +
                                     (distance_m > 0 ? " outside" : " inside") + " the load's surface (" +
                                     CylinderText(load) + "); a lug must lie within " + Metres(kMaxLugStandOff_m) +
                                     " of the surface");
    }
  }
}

void CheckCentreOfMass(const MapReader& load, const physics::LoadParams& params) {
  const double distance_m = SignedDistanceToSurface_m(params.cog_load_m, params);
  if (distance_m > kLimitTolerance) {
    const Eigen::Vector3d& c = params.cog_load_m;
    load.Fail("cog_m", "the centre of mass [" + FormatNumber(c.x()) + ", " + FormatNumber(c.y()) + ", " +
                           FormatNumber(c.z()) + "] is " + Metres(distance_m) + " outside the load (" +
                           CylinderText(params) + "); it must lie inside the cylinder");
  }
}

void CheckInitialJoints(MapReader crane_map, const physics::CraneSetup& setup) {
  // Without an initial: block the keys are named as if it were there, at the crane's line.
  const bool has_block = crane_map.Has("initial");
  MapReader where = has_block ? crane_map.Map("initial") : crane_map;
  const std::string prefix = has_block ? "" : "initial.";
  for (const InitialKey& k : kInitialKeys) {
    const double q = setup.initial_joints[k.axis];
    const crane::AxisLimits& limits = setup.crane.axes[k.axis];
    if (std::isnan(q) || (q >= limits.min - kLimitTolerance && q <= limits.max + kLimitTolerance)) continue;
    double lo = InitialKeyValue(k.axis, limits.min), hi = InitialKeyValue(k.axis, limits.max);
    if (lo > hi) std::swap(lo, hi);  // boom angle runs against theta3
    const std::string key = prefix + k.key;
    where.Fail(key, InitialSource(&where, key, k, InitialKeyValue(k.axis, q)) + " outside the axis limits [" +
                        FormatNumber(lo) + ", " + FormatNumber(hi) + "] " + k.unit + " of crane '" + setup.crane.name +
                        "' (axes." + crane::AxisName(k.axis) + "); initial joints must lie within the axis limits");
  }
}

void CheckStepResolvesRope(const MapReader& where, const std::string& key, const physics::Scenario& scenario) {
  if (!scenario.sim.elastic_rope) return;
  for (const physics::CraneSetup& c : scenario.cranes) {
    const double shortest_m = std::max(c.crane.axes[crane::kHoist].min, 0.1);
    const double k_n_m = c.rope.falls * c.rope.wire_ea_n / shortest_m;
    const double hook_kg = std::max(c.crane.hook_block_mass_kg, 1.0);
    const double period_s = 2.0 * M_PI / std::sqrt(k_n_m / hook_kg);
    const double longest_s = period_s / kStepsPerHookBounce;
    if (scenario.sim.dt_s > longest_s * (1.0 + 1e-9)) {
      char text[400];
      std::snprintf(text, sizeof text,
                    "step %s ms is too long for crane '%s': its hook block (%s) on the shortest line its hoist "
                    "allows (%s of %d falls, EA %.3g N) bounces with a period of %.3g ms; the step must be at most "
                    "1/%d of it, %.3g ms (or shorten the hoist's range, or use sim.rope_model: rigid)",
                    FormatNumber(scenario.sim.dt_s * 1e3).c_str(), c.crane.name.c_str(), Tonnes(hook_kg).c_str(),
                    Metres(shortest_m).c_str(), c.rope.falls, c.rope.wire_ea_n, period_s * 1e3, kStepsPerHookBounce,
                    longest_s * 1e3);
      where.Fail(key, text);
    }
  }
}

void CheckSceneSize(const MapReader& frame, const physics::SteelFrameParams& params) {
  const std::string limit = std::to_string(physics::kMaxSteelFrameMembers);
  if (params.element_count > physics::kMaxSteelFrameMembers) {
    frame.Fail("element_count", "value " + std::to_string(params.element_count) + " is above the limit of " + limit +
                                    " members per scene (allowed range [0, " + limit + "])");
  }
  const int capacity = physics::SteelFrameCapacity(params);
  if (params.element_count > capacity) {
    frame.Fail("element_count", "value " + std::to_string(params.element_count) + " is outside the allowed range [0, " +
                                    std::to_string(capacity) + "] for this grid");
  }
  if (params.element_count == 0 && capacity > physics::kMaxSteelFrameMembers) {
    frame.Fail("element_count", "the whole frame (element_count 0 or absent) of the " + std::to_string(params.bays_x) +
                                    " x " + std::to_string(params.bays_y) + " bay, " + std::to_string(params.storeys) +
                                    " storey grid (bays_x, bays_y, storeys) has " + std::to_string(capacity) +
                                    " members, above the limit of " + limit +
                                    " members per scene; give element_count <= " + limit + " or a smaller grid");
  }
}

}  // namespace rig::config
