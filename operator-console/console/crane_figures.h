// The erection information a console shows, in display units (degrees, tonnes), computed from
// the messages alone. SI stays inside the messages; conversions happen here, at the UI edge.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "crane/crane_params.h"
#include "crane_msgs/lcmt_crane_state.hpp"
#include "crane_msgs/lcmt_operator_command.hpp"
#include "crane_msgs/lcmt_world_state.hpp"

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
// "control".
const char* AlarmCodeName(int code);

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
};

CraneFigures FiguresOf(const crane_msgs::lcmt_crane_state& crane);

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
};

LoadFigures LoadFiguresOf(const crane_msgs::lcmt_world_state& world);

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
