#include "console/crane_figures.h"

#include <cmath>

#include "crane/crane_params.h"

namespace rig::console {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;
constexpr double kStandardGravity_m_s2 = 9.80665;  // tonnes shown are masses at standard g

}  // namespace

Level LmiLevelOf(int lmi_state, bool rated) {
  if (!rated || lmi_state >= 2) return Level::kDanger;
  return lmi_state == 1 ? Level::kWarning : Level::kOk;
}

std::string BlockedMotions(int32_t mask) {
  // Operator words for {axis, +direction, -direction} in axis sense.
  static const char* const kWords[crane::kAxisCount][2] = {{"travel forward", "travel back"},
                                                           {"slew left", "slew right"},
                                                           {"boom down", "boom up"},
                                                           {"hoist down", "hoist up"}};
  std::string out;
  for (int axis = 0; axis < crane::kAxisCount; ++axis) {
    for (int d = 0; d < 2; ++d) {
      const uint32_t bit = crane::BlockBit(axis, d == 0 ? 1 : -1);
      if ((static_cast<uint32_t>(mask) & bit) == 0) continue;
      if (!out.empty()) out += ", ";
      out += kWords[axis][d];
    }
  }
  return out;
}

const char* ControlStateName(int control_state) {
  switch (control_state) {
    case 0:
      return "running";
    case 1:
      return "not armed";
    case 2:
      return "e-stop";
    case 3:
      return "held: link lost";
    case 4:
      return "free";
    case 5:
      return "dead-man released";
  }
  return "?";
}

const char* RunStateName(int run_state) {
  switch (run_state) {
    case 0:
      return "running";
    case 1:
      return "paused";
    case 2:
      return "finished";
    case 3:
      return "stopped by the guard";
  }
  return "?";
}

const char* AlarmCodeName(int code) {
  switch (code) {
    case 1:
      return "LMI warning";
    case 2:
      return "LMI block";
    case 3:
      return "tandem";
    case 4:
      return "collision";
    case 5:
      return "link lost";
    case 6:
      return "e-stop";
    case 7:
      return "guard";
    case 8:
      return "rigging";
    case 9:
      return "control";
    case 10:
      return "session";
  }
  return "?";
}

CraneFigures FiguresOf(const crane_msgs::lcmt_crane_state& c) {
  CraneFigures f;
  f.name = c.name;
  f.crane_index = c.crane_index;
  f.boom_angle_deg = c.boom_angle_rad * kDegPerRad;
  f.working_radius_m = c.working_radius_m;
  f.rope_length_m = c.rope_length_m;
  f.hook_load_t = c.hook_load_n / kStandardGravity_m_s2 / 1000.0;
  f.rated_capacity_t = c.rated_capacity_n / kStandardGravity_m_s2 / 1000.0;
  f.capacity_pct = c.capacity_pct;
  f.dynamic_capacity_pct = c.dynamic_capacity_pct;
  f.lmi_rated = c.lmi_rated != 0;
  f.lmi_level = LmiLevelOf(c.lmi_state, f.lmi_rated);
  f.blocked = BlockedMotions(c.lmi_blocked_mask);
  f.tandem_ok = c.tandem_ok != 0;
  f.cable_angle_deg = c.cable_angle_rad * kDegPerRad;
  f.travel_m = c.travel_m;
  f.slew_deg = c.slew_rad * kDegPerRad;
  f.rigging_attached = c.rigging_attached;
  for (int s = 0; s < 2; ++s) f.sling_tension_t[s] = c.sling_tension_n[s] / kStandardGravity_m_s2 / 1000.0;
  f.control_state = c.control_state;
  f.interlock_mask = c.interlock_mask;
  f.owner_station = c.owner_station;
  f.e_stop_station = c.e_stop_station;
  f.travel_rate_m_s = c.travel_rate_m_s;
  f.slew_rate_deg_s = c.slew_rate_rad_s * kDegPerRad;
  f.boom_rate_deg_s = -c.luff_rate_rad_s * kDegPerRad;  // luff + = boom down
  f.hoist_rate_m_s = -c.rope_rate_m_s;                  // rope + = paying out
  return f;
}

std::array<AxisMotion, crane::kAxisCount> MotionOf(const crane_msgs::lcmt_crane_state& own,
                                                   const crane_msgs::lcmt_operator_command& sent,
                                                   const crane::CraneParams* params, const std::string& station) {
  // Operator sense = axis sense times this sign (boom up = luff down, hoist up = rope in).
  static constexpr double kSign[crane::kAxisCount] = {1.0, 1.0, -1.0, -1.0};
  static constexpr const char* kNames[crane::kAxisCount] = {"travel", "slew", "boom", "hoist"};
  static constexpr const char* kPlus[crane::kAxisCount] = {"fwd", "left", "up", "up"};
  static constexpr bool kAngle[crane::kAxisCount] = {false, true, true, false};
  const double sticks[crane::kAxisCount] = {sent.travel_forward, sent.slew_left, sent.boom_up, sent.hoist_up};
  const double rates[crane::kAxisCount] = {own.travel_rate_m_s, own.slew_rate_rad_s, own.luff_rate_rad_s,
                                           own.rope_rate_m_s};
  const bool running = own.control_state == 0 && own.owner_station == station && sent.dead_man && !sent.e_stop;
  std::array<AxisMotion, crane::kAxisCount> out;
  for (int a = 0; a < crane::kAxisCount; ++a) {
    AxisMotion& m = out[a];
    const double to_display = kAngle[a] ? kDegPerRad : 1.0;
    m.name = kNames[a];
    m.plus = kPlus[a];
    m.unit = kAngle[a] ? "deg" : "m";
    m.stick = sticks[a];
    m.interlocked = (own.interlock_mask & (1 << a)) != 0;
    // The LMI blocks directions in axis sense: the stick's direction times the sign.
    const int direction = sticks[a] * kSign[a] > 0 ? +1 : -1;
    m.blocked = sticks[a] != 0.0 && (static_cast<uint32_t>(own.lmi_blocked_mask) & crane::BlockBit(a, direction)) != 0;
    m.effective = running && !m.interlocked && !m.blocked ? sticks[a] : 0.0;
    m.rate = kSign[a] * rates[a] * to_display;
    m.coasting = m.effective == 0.0 && std::abs(m.rate) > 1e-6;
    if (params != nullptr && params->axes[a].max_accel > 0.0) {
      const double accel = params->axes[a].max_accel * to_display;
      m.max_rate = params->axes[a].max_speed * to_display;
      m.stop_time_s = std::abs(m.rate) / accel;
      m.stop_distance = m.rate * std::abs(m.rate) / (2.0 * accel);
    }
  }
  return out;
}

LoadFigures LoadFiguresOf(const crane_msgs::lcmt_world_state& w) {
  LoadFigures f;
  f.tilt_deg = w.load_tilt_rad * kDegPerRad;
  f.clearance_m = w.load_clearance_m;
  f.speed_m_s = w.load_speed_m_s;
  f.supported_pct = 100.0 * w.load_supported_fraction;
  return f;
}

NearestObstacle NearestOf(const crane_msgs::lcmt_world_state& w, int crane) {
  NearestObstacle best;
  for (const crane_msgs::lcmt_clearance& c : w.clearances) {
    if (c.crane_index != crane) continue;
    if (best.known && c.distance_m >= best.distance_m) continue;
    best.known = true;
    best.within_watch = c.nearest_kind != 0;
    const size_t slash = c.part.find('/');
    best.part = slash == std::string::npos ? c.part : c.part.substr(slash + 1);
    best.obstacle = c.nearest;
    best.distance_m = c.distance_m;
    best.level = c.level;
  }
  return best;
}

}  // namespace rig::console
