// The erection information a console shows, in display units (degrees, tonnes), computed from
// the messages alone. SI stays inside the messages; conversions happen here, at the UI edge.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "crane/crane_params.h"
#include "crane_msgs/lcmt_crane_state.hpp"
#include "crane_msgs/lcmt_operator_command.hpp"
#include "crane_msgs/lcmt_world_state.hpp"

namespace rig::physics {
struct Scenario;
}  // namespace rig::physics

namespace rig::console {

// Severity of a figure or banner: green, neutral, amber, red.
enum class Level { kOk, kInfo, kWarning, kDanger };

// LMI colour from the LMI's own state (physics applies the thresholds and their hysteresis from
// the crane's lmi section): ok, warning, blocking = danger; outside the chart (not rated) = danger.
Level LmiLevelOf(int lmi_state, bool rated);

// Blocked directions of lmi_blocked_mask in the operator's words, comma separated, in axis
// order: "travel forward, slew left, boom down, hoist up". Empty if none. Bits are
// crane::BlockBit(axis, direction) in axis sense: luff + = boom down, hoist + = hook down.
std::string BlockedMotions(int32_t lmi_blocked_mask);

// "running", "not armed", "e-stop", "held: link lost", "free", "dead-man released", or "?".
const char* ControlStateName(int control_state);
// "running", "paused", "finished", "stopped by the guard", or "?".
const char* RunStateName(int run_state);
// "LMI warning", "LMI block", "tandem", "collision", "link lost", "e-stop", "guard", "rigging",
// "control", "session", "clearance", "instructor".
const char* AlarmCodeName(int code);

// Whether the event list shows an lcmt_alarm of this code: every alarm (1-7, 11), rigging (8),
// control (9) and session (10) events; not instructor actions (12: the instructor's own channel,
// which a trainee's station does not see) nor unknown codes.
bool ShownInEventList(int code);

// Whether physics raises this code only as an active alarm inside lcmt_world_state (LMI warning
// and block, tandem, guard, clearance), not as a one-shot message on "events": the console logs
// such an alarm as an event itself when it appears (ConsoleModel::OnWorldState).
bool RaisedOnlyInWorldState(int code);

struct CraneFigures {
  std::string name;
  int crane_index = 0;
  double boom_angle_deg = 0.0;  // above the horizontal
  double working_radius_m = 0.0;
  double rope_length_m = 0.0;     // hoist rope paid out
  double hook_load_t = 0.0;       // rope tension at the tip / g, tonnes (1000 kg)
  double rated_capacity_t = 0.0;  // load chart at the working radius, tonnes
  double capacity_pct = 0.0;          // the LMI's (filtered) reading, %
  double dynamic_capacity_pct = 0.0;  // the raw reading, %
  bool lmi_rated = true;              // false: outside the chart's radius range
  Level lmi_level = Level::kOk;
  std::string blocked;  // BlockedMotions()
  bool tandem_ok = true;
  double cable_angle_deg = 0.0;  // hoist line from vertical
  double travel_m = 0.0;
  double slew_deg = 0.0;
  int rigging_attached = 0;
  double sling_tension_t[2] = {0.0, 0.0};  // each tied sling's pull / g, tonnes (0: slack)
  int control_state = 4;
  int interlock_mask = 0;
  std::string owner_station;
  std::string e_stop_station;
  // Joint rates, operator display units.
  double travel_rate_m_s = 0.0;
  double slew_rate_deg_s = 0.0;   // + = left (counter-clockwise from above)
  double boom_rate_deg_s = 0.0;   // + = boom up
  double hoist_rate_m_s = 0.0;    // + = hook up
  double hook_height_m = 0.0;     // hook block centre above the ground (world z; the ground is z = 0)
};

CraneFigures FiguresOf(const crane_msgs::lcmt_crane_state& crane);

// The tandem rule (lcmt_crane_state.tandem_ok): tandem_factor x hook load within the chart, so a
// crane sharing the load may carry at most rated / tandem_factor. The margin is taken from the
// hook load the panel shows (the rope tension now), while physics' tandem_ok judges the LMI's
// filtered load: under a swinging load the two may disagree for a moment.
struct TandemFigures {
  bool rated = true;                // false: outside the chart, no capacity to derate
  double tandem_factor = 1.2;       // from the scenario's crane, else the rig's 1.2
  double derated_capacity_t = 0.0;  // rated capacity / tandem_factor, tonnes
  double margin_t = 0.0;            // derated capacity - hook load, tonnes (negative: exceeded)
  double margin_pct = 0.0;          // margin_t as % of the derated capacity
};

TandemFigures TandemOf(const CraneFigures& crane, double tandem_factor = 1.2);

// Each crane's share of the load: its hook load over the sum of both hook loads, %. Unknown
// (known = false, both 0) while the sum is below 0.1 t (nothing hangs on the hooks).
struct LoadShare {
  bool known = false;
  double own_pct = 0.0;
  double partner_pct = 0.0;
};

LoadShare LoadShareOf(const CraneFigures& own, const CraneFigures& partner);

// One axis of the own crane as the motion panel shows it, operator sense, display units (m and
// m/s for travel and hoist, deg and deg/s for slew and boom).
struct AxisMotion {
  const char* name = "";       // "travel", "slew", "boom", "hoist"
  const char* plus = "";       // the + direction: "fwd", "left", "up", "up"
  const char* unit = "";       // "m" or "deg"
  double stick = 0.0;          // sent to physics, -1..1
  double effective = 0.0;      // what physics applies of it (see EffectiveStick)
  bool interlocked = false;    // the stick must return to neutral first
  bool blocked = false;        // the LMI blocks the direction the stick asks for
  double rate = 0.0;           // measured, unit/s
  double max_rate = 0.0;       // unit/s; 0 if the scenario is not known
  double stop_time_s = 0.0;    // time to stop from `rate` at the axis's acceleration limit
  double stop_distance = 0.0;  // how far it goes meanwhile, unit, signed like `rate`
  bool coasting = false;       // moving with nothing commanding it: it is coming to a stop
};

// The four axes in crane::Axis order. `sent` is the latest command this console sent; `params`
// (axis limits) may be null, then max_rate and the stopping figures are 0. A stick counts as
// applied only while this station (`station`) owns the running crane (control_state 0), its
// axis is not interlocked and the LMI does not block that direction.
std::array<AxisMotion, crane::kAxisCount> MotionOf(const crane_msgs::lcmt_crane_state& own,
                                                   const crane_msgs::lcmt_operator_command& sent,
                                                   const crane::CraneParams* params, const std::string& station);

struct LoadFigures {
  double tilt_deg = 0.0;       // load axis above the horizontal
  double clearance_m = 0.0;    // lowest point above the ground
  double speed_m_s = 0.0;      // centre of mass
  double supported_pct = 0.0;  // weight on supports rather than slings
  double wind_m_s = 0.0;       // horizontal wind speed now
  double wind_toward_deg = 0.0;  // where it blows to, world heading from +x, CCW, [0, 360)
};

LoadFigures LoadFiguresOf(const crane_msgs::lcmt_world_state& world);

// One line of a plan (top view), world x and y, metres.
struct PlanLine {
  double from_m[2] = {0.0, 0.0};
  double to_m[2] = {0.0, 0.0};
  int kind = 0;  // steel: 0 column (a point in plan when it is plumb), 1 beam, 2 brace
};

// What the console knows of the static site. It comes from the scenario the console was started
// with (--scenario; the launcher always passes it): the console does not subscribe to
// lcmt_scene_description. Without a scenario the foundation and the steel are unknown and the
// load is taken as kAssumedLoadLength_m long with its centre of mass at its middle.
struct ConsoleSite {
  static constexpr double kAssumedLoadLength_m = 30.0;
  bool known = false;                            // a scenario was given
  double foundation_top_m[3] = {0.0, 0.0, 0.0};  // top centre of the foundation plinth, world
  double foundation_size_m[3] = {0.0, 0.0, 0.0};
  double load_length_m = kAssumedLoadLength_m;  // the vessel's cylinder, along its axis (body z)
  double load_diameter_m = 4.5;
  double load_cog_m[3] = {0.0, 0.0, 0.0};  // centre of mass in the load frame (origin at the cylinder's centre)
  double tandem_factor[2] = {1.2, 1.2};    // per crane index
  double max_radius_m[2] = {0.0, 0.0};     // per crane index, boom foot offset + boom length (boom level); 0 unknown
  std::vector<PlanLine> steel;             // the members projected on the ground, each plan line once (DropPlanRepeats)
};

// Copies what the panels need out of the scenario (null: nothing known). Call once.
ConsoleSite SiteOf(const physics::Scenario* scenario);

// The load's axis in the world: the load body (kind 3 in world.bodies) is the vessel, its body z
// the axis from the bottom (tail) to the top, its position the centre of mass. Without the body
// (known = false) every point is load_cog_world_m.
struct LoadAxis {
  bool known = false;
  double bottom_m[3] = {0.0, 0.0, 0.0};  // centre of the bottom (tail) end face, world
  double top_m[3] = {0.0, 0.0, 0.0};     // centre of the top end face, world
  double cog_m[3] = {0.0, 0.0, 0.0};     // centre of mass, world
};

LoadAxis LoadAxisOf(const crane_msgs::lcmt_world_state& world, const ConsoleSite& site);

// Where the load is against its target, the foundation.
struct TargetFigures {
  bool known = false;           // the foundation is known (a scenario)
  double above_target_m = 0.0;  // the load's lowest point (load_clearance_m) above the foundation top
  double to_target_m = 0.0;     // horizontal: the load's bottom centre (LoadAxis) to the foundation centre
  bool from_bottom = false;     // false: from the centre of mass (no load body in the world state)
};

TargetFigures TargetOf(const crane_msgs::lcmt_world_state& world, const ConsoleSite& site);

// The world rectangle a top view shows: both cranes with their working-radius circles, the load,
// the foundation and the steel near the cranes (member ends within a crane's working radius +
// kSteelWatch_m of its base), plus margin_m all round; at least 20 m each way.
constexpr double kSteelWatch_m = 15.0;
struct PlanBounds {
  double min_m[2] = {0.0, 0.0};
  double max_m[2] = {0.0, 0.0};
};

PlanBounds PlanBoundsOf(const crane_msgs::lcmt_world_state& world, const ConsoleSite& site, double margin_m = 5.0);

// The nearest obstacle to a group of parts (physics' clearances, lcmt_clearance).
struct NearestObstacle {
  bool known = false;       // false: the world state carries no clearance for these parts
  bool within_watch = false;  // false: nothing within distance_m (the watch distance)
  std::string part;         // "rope" (the crane's name dropped), "load"
  std::string obstacle;     // "steel/1234 (column)", "tail/boom"
  double distance_m = 0.0;
  int level = 0;            // 0 clear, 1 warning, 2 alarm
};

// The least clearance among crane `crane`'s hook, rope and boom; crane -1: the load's.
NearestObstacle NearestOf(const crane_msgs::lcmt_world_state& world, int crane);

}  // namespace rig::console
