#include "console/crane_figures.h"

#include <algorithm>
#include <cmath>

#include "crane/crane_params.h"
#include "crane/plan_repeats.h"
#include "physics/scenario.h"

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
    case 11:
      return "clearance";
    case 12:
      return "instructor";
  }
  return "?";
}

bool ShownInEventList(int code) { return code >= 1 && code <= 11; }

bool RaisedOnlyInWorldState(int code) { return code == 1 || code == 2 || code == 3 || code == 7 || code == 11; }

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
  f.hook_height_m = c.hook_world_m[2];
  return f;
}

TandemFigures TandemOf(const CraneFigures& crane, double tandem_factor) {
  TandemFigures t;
  t.tandem_factor = tandem_factor > 0.0 ? tandem_factor : 1.2;
  t.rated = crane.lmi_rated && crane.rated_capacity_t > 0.0;
  if (!t.rated) return t;
  t.derated_capacity_t = crane.rated_capacity_t / t.tandem_factor;
  t.margin_t = t.derated_capacity_t - crane.hook_load_t;
  t.margin_pct = 100.0 * t.margin_t / t.derated_capacity_t;
  return t;
}

LoadShare LoadShareOf(const CraneFigures& own, const CraneFigures& partner) {
  LoadShare s;
  // A rope pushes nothing: a negative reading (noise on an empty hook) counts as 0.
  const double a = std::max(0.0, own.hook_load_t), b = std::max(0.0, partner.hook_load_t);
  if (a + b < 0.1) return s;
  s.known = true;
  s.own_pct = 100.0 * a / (a + b);
  s.partner_pct = 100.0 - s.own_pct;
  return s;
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
  f.wind_m_s = std::hypot(w.wind_world_m_s[0], w.wind_world_m_s[1]);
  f.wind_toward_deg = std::fmod(std::atan2(w.wind_world_m_s[1], w.wind_world_m_s[0]) * kDegPerRad + 360.0, 360.0);
  return f;
}

ConsoleSite SiteOf(const physics::Scenario* scenario) {
  ConsoleSite site;
  if (scenario == nullptr) return site;
  site.known = true;
  const physics::BoxSite& f = scenario->foundation;
  for (int i = 0; i < 3; ++i) {
    site.foundation_top_m[i] = f.center_m[i] + (i == 2 ? 0.5 * f.size_m[2] : 0.0);
    site.foundation_size_m[i] = f.size_m[i];
    site.load_cog_m[i] = scenario->load.cog_load_m[i];
  }
  site.load_length_m = scenario->load.length_m;
  site.load_diameter_m = scenario->load.diameter_m;
  for (size_t c = 0; c < scenario->cranes.size() && c < 2; ++c) {
    site.tandem_factor[c] = scenario->cranes[c].crane.tandem_factor;
    site.max_radius_m[c] = scenario->cranes[c].crane.geometry.a2_m + scenario->cranes[c].crane.geometry.d4_m;
  }
  site.steel.reserve(scenario->steel.size());
  for (const physics::SteelElement& e : scenario->steel) {
    PlanLine line;
    line.from_m[0] = e.start_m.x();
    line.from_m[1] = e.start_m.y();
    line.to_m[0] = e.end_m.x();
    line.to_m[1] = e.end_m.y();
    line.kind = static_cast<int>(e.kind);
    site.steel.push_back(line);
  }
  crane::DropPlanRepeats(&site.steel);  // one line per plan segment, not one per storey
  return site;
}

LoadAxis LoadAxisOf(const crane_msgs::lcmt_world_state& w, const ConsoleSite& site) {
  LoadAxis axis;
  for (int i = 0; i < 3; ++i) axis.bottom_m[i] = axis.top_m[i] = axis.cog_m[i] = w.load_cog_world_m[i];
  for (const crane_msgs::lcmt_body_pose& b : w.bodies) {
    if (b.kind != 3) continue;
    const double qw = b.quaternion_wxyz[0], qx = b.quaternion_wxyz[1], qy = b.quaternion_wxyz[2],
                 qz = b.quaternion_wxyz[3];
    // Body-to-world rotation of a unit quaternion.
    const double r[3][3] = {{1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qw * qz), 2 * (qx * qz + qw * qy)},
                            {2 * (qx * qy + qw * qz), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qw * qx)},
                            {2 * (qx * qz - qw * qy), 2 * (qy * qz + qw * qx), 1 - 2 * (qx * qx + qy * qy)}};
    const double half = 0.5 * site.load_length_m;
    for (int i = 0; i < 3; ++i) {
      // Cylinder centre = centre of mass - R * cog (load frame); the end faces at -/+ half along body z.
      double centre = b.position_m[i];
      for (int j = 0; j < 3; ++j) centre -= r[i][j] * site.load_cog_m[j];
      axis.cog_m[i] = b.position_m[i];
      axis.bottom_m[i] = centre - r[i][2] * half;
      axis.top_m[i] = centre + r[i][2] * half;
    }
    axis.known = true;
    break;
  }
  return axis;
}

TargetFigures TargetOf(const crane_msgs::lcmt_world_state& w, const ConsoleSite& site) {
  TargetFigures t;
  if (!site.known) return t;
  t.known = true;
  t.above_target_m = w.load_clearance_m - site.foundation_top_m[2];
  const LoadAxis axis = LoadAxisOf(w, site);
  t.from_bottom = axis.known;
  t.to_target_m = std::hypot(axis.bottom_m[0] - site.foundation_top_m[0], axis.bottom_m[1] - site.foundation_top_m[1]);
  return t;
}

PlanBounds PlanBoundsOf(const crane_msgs::lcmt_world_state& w, const ConsoleSite& site, double margin_m) {
  PlanBounds b;
  bool any = false;
  auto add = [&](double x, double y, double r) {
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(r)) return;
    if (!any) {
      b.min_m[0] = b.max_m[0] = x;
      b.min_m[1] = b.max_m[1] = y;
      any = true;
    }
    b.min_m[0] = std::min(b.min_m[0], x - r);
    b.max_m[0] = std::max(b.max_m[0], x + r);
    b.min_m[1] = std::min(b.min_m[1], y - r);
    b.max_m[1] = std::max(b.max_m[1], y + r);
  };
  for (const crane_msgs::lcmt_crane_state& c : w.cranes) {
    add(c.base_world_m[0], c.base_world_m[1], std::max(0.0, c.working_radius_m));
    add(c.hook_world_m[0], c.hook_world_m[1], 0.0);
  }
  const LoadAxis axis = LoadAxisOf(w, site);
  add(axis.bottom_m[0], axis.bottom_m[1], 0.5 * site.load_diameter_m);
  add(axis.top_m[0], axis.top_m[1], 0.5 * site.load_diameter_m);
  if (site.known) {
    add(site.foundation_top_m[0], site.foundation_top_m[1],
        0.5 * std::max(site.foundation_size_m[0], site.foundation_size_m[1]));
  }
  // The steel a boom or rope could meet soon: member ends within a crane's working radius plus
  // kSteelWatch_m. Not all of it: a 100 m frame would shrink the lift to a few pixels.
  for (const crane_msgs::lcmt_crane_state& c : w.cranes) {
    const double reach = c.working_radius_m + kSteelWatch_m;
    for (const PlanLine& m : site.steel) {
      for (const double* end : {m.from_m, m.to_m}) {
        if (std::hypot(end[0] - c.base_world_m[0], end[1] - c.base_world_m[1]) <= reach) add(end[0], end[1], 0.0);
      }
    }
  }
  for (int i = 0; i < 2; ++i) {
    b.min_m[i] -= margin_m;
    b.max_m[i] += margin_m;
    const double short_by = 20.0 - (b.max_m[i] - b.min_m[i]);
    if (short_by > 0.0) {
      b.min_m[i] -= 0.5 * short_by;
      b.max_m[i] += 0.5 * short_by;
    }
  }
  return b;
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
