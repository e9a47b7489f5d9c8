#include "physics-proc/world_messages.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>

namespace rig::physics_proc {
namespace {

template <int N>
void Copy3(const Eigen::Vector3d& v, double (&out)[N]) {
  static_assert(N == 3);
  for (int i = 0; i < 3; ++i) out[i] = v[i];
}

}  // namespace

void FillBodies(const physics::Simulation& sim, std::vector<crane_msgs::lcmt_body_pose>* out) {
  const std::vector<physics::BodyInfo>& bodies = sim.suspension().bodies();
  out->resize(bodies.size());
  for (size_t i = 0; i < bodies.size(); ++i) {
    crane_msgs::lcmt_body_pose& p = (*out)[i];
    p.id = static_cast<int16_t>(i);
    p.kind = static_cast<int8_t>(bodies[i].kind);
    p.crane_index = bodies[i].crane_index;
    Eigen::Vector3d position_m;
    Eigen::Vector4d quaternion_wxyz;
    sim.suspension().BodyPose(i, &position_m, &quaternion_wxyz);
    for (int k = 0; k < 3; ++k) p.position_m[k] = static_cast<float>(position_m[k]);
    for (int k = 0; k < 4; ++k) p.quaternion_wxyz[k] = static_cast<float>(quaternion_wxyz[k]);
  }
}

crane_msgs::lcmt_world_state MakeWorldState(const physics::Simulation& sim, double real_time_factor,
                                            int8_t run_state, const std::vector<CraneLinkStatus>& links,
                                            const std::vector<crane_msgs::lcmt_alarm>& alarms,
                                            const WorldIdentity& identity) {
  crane_msgs::lcmt_world_state m;
  m.session_id = identity.session_id;
  m.boot_id = identity.boot_id;
  m.epoch = identity.epoch;
  const int64_t utime = std::llround(sim.time_s() * 1e6);
  m.utime = utime;
  m.step = sim.step_count();
  m.real_time_factor = real_time_factor;
  m.run_state = run_state;
  const auto& scenario = sim.scenario();
  m.num_cranes = static_cast<int8_t>(sim.crane_count());
  for (int i = 0; i < sim.crane_count(); ++i) {
    const physics::CraneReadings& r = sim.readings(i);
    const crane::JointState& q = sim.control(i).joints;
    crane_msgs::lcmt_crane_state c;
    c.utime = utime;
    c.name = scenario.cranes[i].crane.name;
    c.crane_index = static_cast<int8_t>(i);
    c.travel_m = q.position[crane::kTravel];
    c.slew_rad = q.position[crane::kSlew];
    c.luff_rad = q.position[crane::kLuff];
    c.rope_length_m = q.position[crane::kHoist];
    c.travel_rate_m_s = q.velocity[crane::kTravel];
    c.slew_rate_rad_s = q.velocity[crane::kSlew];
    c.luff_rate_rad_s = q.velocity[crane::kLuff];
    c.rope_rate_m_s = q.velocity[crane::kHoist];
    Copy3(r.boom.slew_axis_world_m, c.base_world_m);
    c.heading_rad = scenario.cranes[i].crane.geometry.theta1_rad;
    Copy3(r.boom.tip_world_m, c.boom_tip_world_m);
    c.boom_angle_rad = r.boom.boom_angle_rad;
    c.working_radius_m = r.boom.working_radius_m;
    Copy3(r.hook_world_m, c.hook_world_m);
    c.cable_angle_rad = r.cable_angle_rad;
    c.hook_load_n = r.hook_load_n;
    c.rated_capacity_n = r.lmi.rated_capacity_n;
    c.capacity_pct = std::min(r.lmi.filtered_capacity_pct, 1e6);
    c.dynamic_capacity_pct = std::min(r.lmi.capacity_pct, 1e6);
    c.lmi_rated = r.lmi.rated;
    c.lmi_state = static_cast<int8_t>(r.lmi.state);
    c.lmi_blocked_mask = static_cast<int32_t>(r.lmi.blocked_mask);
    c.tandem_ok = r.lmi.tandem_ok;
    c.rigging_attached = static_cast<int8_t>(r.tied_slings);
    const int slings = static_cast<int>(scenario.cranes[i].rigging.lugs.size());
    for (int s = 0; s < 2; ++s) c.sling_tension_n[s] = s < slings ? sim.suspension().SlingTension_n(i, s) : 0.0;
    const CraneLinkStatus link = i < static_cast<int>(links.size()) ? links[i] : CraneLinkStatus{};
    c.control_state = link.control_state;
    c.interlock_mask = link.interlock_mask;
    c.owner_station = link.owner_station;
    c.e_stop_station = link.e_stop_station;
    m.cranes.push_back(c);
  }
  FillBodies(sim, &m.bodies);
  m.num_bodies = static_cast<int16_t>(m.bodies.size());
  m.load_tilt_rad = sim.load_tilt_rad();
  Copy3(sim.load_cog_world_m(), m.load_cog_world_m);
  m.load_speed_m_s = sim.load_speed_m_s();
  m.load_clearance_m = sim.load_clearance_m();
  m.load_supported_fraction = sim.load_supported_fraction();
  Copy3(sim.wind_m_s(), m.wind_world_m_s);
  const size_t n = std::min<size_t>(alarms.size(), 16);
  m.alarms.assign(alarms.begin(), alarms.begin() + static_cast<std::ptrdiff_t>(n));
  m.num_alarms = static_cast<int8_t>(n);
  const physics::ClearanceMonitor& monitor = sim.clearance();
  for (size_t p = 0; p < monitor.parts().size(); ++p) {
    m.clearances.push_back(MakeClearance(monitor, p));
  }
  m.num_clearances = static_cast<int8_t>(m.clearances.size());
  return m;
}

crane_msgs::lcmt_clearance MakeClearance(const physics::ClearanceMonitor& monitor, size_t part) {
  const physics::ClearancePart& p = monitor.parts()[part];
  const physics::Clearance& c = monitor.clearances()[part];
  crane_msgs::lcmt_clearance m;
  m.part = p.name;
  m.crane_index = static_cast<int8_t>(p.crane);
  m.nearest = monitor.ObstacleName(c);
  m.nearest_kind = static_cast<int8_t>(c.obstacle);
  m.distance_m = c.distance_m;
  for (int i = 0; i < 3; ++i) {
    m.point_part_m[i] = static_cast<float>(c.on_part_m[i]);
    m.point_nearest_m[i] = static_cast<float>(c.on_obstacle_m[i]);
  }
  m.level = c.level;
  return m;
}

std::vector<crane_msgs::lcmt_scene_description> MakeSceneDescription(const physics::Scenario& scenario,
                                                                     int elements_per_chunk) {
  crane_msgs::lcmt_scene_description base;
  base.utime = 0;
  base.total_elements = static_cast<int32_t>(scenario.steel.size());
  // Identify the scene by its member count and geometry: the renderer drops its cache on change.
  size_t h = std::hash<std::string>{}(scenario.name + scenario.scene_file);
  for (const auto& e : scenario.steel) h = h * 1315423911u + std::hash<double>{}(e.start_m.sum() + 3.0 * e.end_m.sum());
  base.scene_hash = static_cast<int64_t>(h & 0x7fffffffffffffffull);
  base.num_cranes = static_cast<int8_t>(scenario.cranes.size());
  for (const auto& setup : scenario.cranes) {
    const crane::CraneGeometry& g = setup.crane.geometry;
    crane_msgs::lcmt_crane_geometry c;
    c.name = setup.crane.name;
    c.base_world_m[0] = g.x0_m;
    c.base_world_m[1] = g.y0_m;
    c.base_world_m[2] = g.z0_m;
    c.heading_rad = g.theta1_rad;
    c.d1_m = g.d1_m;
    c.a2_m = g.a2_m;
    c.d3_m = g.d3_m;
    c.boom_length_m = g.d4_m;
    c.track_length_m = g.track_length_m;
    c.track_gauge_m = g.track_gauge_m;
    for (int k = 0; k < 3; ++k) c.hook_block_size_m[k] = setup.rigging.hook_block_size_m[k];
    c.spreader_length_m = setup.rigging.spreader_length_m;
    c.sling_length_m = setup.rigging.sling_length_m;
    base.cranes.push_back(c);
  }
  base.load_length_m = scenario.load.length_m;
  base.load_diameter_m = scenario.load.diameter_m;
  const Eigen::Vector3d top = scenario.foundation.center_m + 0.5 * scenario.foundation.size_m.z() * Eigen::Vector3d::UnitZ();
  Copy3(top, base.foundation_world_m);
  Copy3(scenario.foundation.size_m, base.foundation_size_m);
  base.num_saddles = static_cast<int8_t>(std::min<size_t>(scenario.saddles.size(), 8));
  for (int i = 0; i < base.num_saddles; ++i) {
    std::vector<double> c(scenario.saddles[i].center_m.data(), scenario.saddles[i].center_m.data() + 3);
    std::vector<double> s(scenario.saddles[i].size_m.data(), scenario.saddles[i].size_m.data() + 3);
    base.saddle_center_world_m.push_back(c);
    base.saddle_size_m.push_back(s);
  }
  const int per = std::max(1, elements_per_chunk);
  const int total = static_cast<int>(scenario.steel.size());
  const int chunks = std::max(1, (total + per - 1) / per);
  std::vector<crane_msgs::lcmt_scene_description> out;
  for (int k = 0; k < chunks; ++k) {
    crane_msgs::lcmt_scene_description m = base;
    m.chunk_index = k;
    m.chunk_count = chunks;
    for (int i = k * per; i < std::min(total, (k + 1) * per); ++i) {
      const physics::SteelElement& e = scenario.steel[i];
      crane_msgs::lcmt_steel_element x;
      x.id = e.id;
      x.kind = static_cast<int8_t>(e.kind);
      for (int j = 0; j < 3; ++j) {
        x.start_m[j] = static_cast<float>(e.start_m[j]);
        x.end_m[j] = static_cast<float>(e.end_m[j]);
      }
      x.depth_m = static_cast<float>(e.depth_m);
      x.width_m = static_cast<float>(e.width_m);
      m.elements.push_back(x);
    }
    m.num_elements = static_cast<int32_t>(m.elements.size());
    out.push_back(std::move(m));
  }
  return out;
}

crane_msgs::lcmt_alarm MakeAlarm(double time_s, int8_t code, int8_t severity, int8_t crane_index,
                                 const std::string& text, float value) {
  crane_msgs::lcmt_alarm a;
  a.utime = std::llround(time_s * 1e6);
  a.code = code;
  a.severity = severity;
  a.crane_index = crane_index;
  a.object_a = "";
  a.object_b = "";
  a.position_m[0] = a.position_m[1] = a.position_m[2] = 0.0f;
  a.value = value;
  a.text = text.substr(0, 250);
  return a;
}

crane_msgs::lcmt_alarm MakeCollisionAlarm(const physics::CollisionEvent& event,
                                          const std::vector<std::string>& crane_names) {
  const std::string a = physics::DescribeGeom(event.a, crane_names);
  const std::string b = physics::DescribeGeom(event.b, crane_names);
  const int8_t crane = event.a.crane_index >= 0 ? event.a.crane_index : event.b.crane_index;
  crane_msgs::lcmt_alarm m = MakeAlarm(event.time_s, kAlarmCollision, event.clash ? 2 : 0, crane,
                                       "collision " + a + " / " + b, static_cast<float>(event.depth_m));
  m.object_a = a.substr(0, 60);
  m.object_b = b.substr(0, 60);
  for (int k = 0; k < 3; ++k) m.position_m[k] = static_cast<float>(event.position_m[k]);
  return m;
}

}  // namespace rig::physics_proc
