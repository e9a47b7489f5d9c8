// Value rules for decoded crane_msgs messages. Ranges come from the field comments in
// lcmtypes/*.lcm. Only enums, indices, operator axes and quaternions get a range; physical values
// are only required to be finite (a NaN is always a bug upstream, a large value may be a real
// scenario and is for the consumer to judge).
#include <limits>

#include "transport/message_rules.h"

namespace rig::transport::internal {
namespace {

constexpr int64_t kInt32Max = std::numeric_limits<int32_t>::max();
constexpr int64_t kInt64Max = std::numeric_limits<int64_t>::max();

// Checks each element of `items` as array `array` with its Check overload.
template <typename E>
bool CheckElements(FieldCheck* check, const char* array, const std::vector<E>& items) {
  for (size_t i = 0; i < items.size(); ++i) {
    PathScope scope(check->path(), array, static_cast<int64_t>(i));
    if (!Check(items[i], check)) return false;
  }
  return true;
}

// double[n][3] arrays of the scene description: every row has 3 finite values.
bool CheckRows(FieldCheck* check, const char* array, const std::vector<std::vector<double>>& rows) {
  for (size_t i = 0; i < rows.size(); ++i) {
    PathScope scope(check->path(), array, static_cast<int64_t>(i));
    if (!check->CountMatches("columns", 3, "row", rows[i].size(), 3) ||
        !check->Finite("", rows[i].data(), 3)) {
      return false;
    }
  }
  return true;
}

}  // namespace

bool Check(const crane_msgs::lcmt_body_pose& m, FieldCheck* c) {
  return c->InRange("kind", m.kind, 0, 3) && c->InRange("crane_index", m.crane_index, -1, 1) &&
         c->Finite("position_m", m.position_m, 3) &&
         c->UnitQuaternion("quaternion_wxyz", m.quaternion_wxyz);
}

bool Check(const crane_msgs::lcmt_steel_element& m, FieldCheck* c) {
  return c->InRange("kind", m.kind, 0, 2) && c->Finite("start_m", m.start_m, 3) &&
         c->Finite("end_m", m.end_m, 3) && c->AtLeast("depth_m", m.depth_m, 0.0) &&
         c->AtLeast("width_m", m.width_m, 0.0);
}

bool Check(const crane_msgs::lcmt_crane_geometry& m, FieldCheck* c) {
  return c->MaxChars("name", m.name, kMaxNameChars) &&
         c->Finite("base_world_m", m.base_world_m, 3) && c->Finite("heading_rad", m.heading_rad) &&
         c->Finite("d1_m", m.d1_m) && c->Finite("a2_m", m.a2_m) && c->Finite("d3_m", m.d3_m) &&
         c->AtLeast("boom_length_m", m.boom_length_m, 0.0) &&
         c->AtLeast("track_length_m", m.track_length_m, 0.0) &&
         c->AtLeast("track_gauge_m", m.track_gauge_m, 0.0) &&
         c->Finite("hook_block_size_m", m.hook_block_size_m, 3) &&
         c->AtLeast("spreader_length_m", m.spreader_length_m, 0.0) &&
         c->AtLeast("sling_length_m", m.sling_length_m, 0.0);
}

bool Check(const crane_msgs::lcmt_crane_state& m, FieldCheck* c) {
  return c->MaxChars("name", m.name, kMaxNameChars) &&
         c->InRange("crane_index", m.crane_index, 0, 1) && c->Finite("travel_m", m.travel_m) &&
         c->Finite("slew_rad", m.slew_rad) && c->Finite("luff_rad", m.luff_rad) &&
         c->Finite("rope_length_m", m.rope_length_m) &&
         c->Finite("travel_rate_m_s", m.travel_rate_m_s) &&
         c->Finite("slew_rate_rad_s", m.slew_rate_rad_s) &&
         c->Finite("luff_rate_rad_s", m.luff_rate_rad_s) &&
         c->Finite("rope_rate_m_s", m.rope_rate_m_s) &&
         c->Finite("base_world_m", m.base_world_m, 3) && c->Finite("heading_rad", m.heading_rad) &&
         c->Finite("boom_tip_world_m", m.boom_tip_world_m, 3) &&
         c->Finite("boom_angle_rad", m.boom_angle_rad) &&
         c->Finite("working_radius_m", m.working_radius_m) &&
         c->Finite("hook_world_m", m.hook_world_m, 3) &&
         c->Finite("cable_angle_rad", m.cable_angle_rad) &&
         c->Finite("hook_load_n", m.hook_load_n) &&
         c->Finite("rated_capacity_n", m.rated_capacity_n) &&
         c->Finite("capacity_pct", m.capacity_pct) && c->Finite("dynamic_capacity_pct", m.dynamic_capacity_pct) &&
         c->Boolean("lmi_rated", m.lmi_rated) && c->InRange("lmi_state", m.lmi_state, 0, 2) &&
         c->Boolean("tandem_ok", m.tandem_ok) &&
         c->InRange("rigging_attached", m.rigging_attached, 0, 16) &&
         c->AtLeast("sling_tension_n", m.sling_tension_n[0], 0.0) &&
         c->AtLeast("sling_tension_n", m.sling_tension_n[1], 0.0) &&
         c->InRange("control_state", m.control_state, 0, 5) &&
         c->InRange("interlock_mask", m.interlock_mask, 0, 15) &&
         c->MaxChars("owner_station", m.owner_station, kMaxNameChars) &&
         c->MaxChars("e_stop_station", m.e_stop_station, kMaxStationListChars);
}

bool Check(const crane_msgs::lcmt_clearance& m, FieldCheck* c) {
  return c->NotEmpty("part", m.part) && c->MaxChars("part", m.part, kMaxNameChars) &&
         c->InRange("crane_index", m.crane_index, -1, 1) && c->MaxChars("nearest", m.nearest, kMaxNameChars) &&
         c->InRange("nearest_kind", m.nearest_kind, 0, 2) && c->AtLeast("distance_m", m.distance_m, 0.0) &&
         c->Finite("point_part_m", m.point_part_m, 3) && c->Finite("point_nearest_m", m.point_nearest_m, 3) &&
         c->InRange("level", m.level, 0, 2);
}

bool Check(const crane_msgs::lcmt_alarm& m, FieldCheck* c) {
  return c->InRange("code", m.code, 1, 12) && c->InRange("severity", m.severity, 0, 2) &&
         c->InRange("crane_index", m.crane_index, -1, 1) &&
         c->MaxChars("object_a", m.object_a, kMaxNameChars) &&
         c->MaxChars("object_b", m.object_b, kMaxNameChars) &&
         c->Finite("position_m", m.position_m, 3) && c->Finite("value", m.value) &&
         c->MaxChars("text", m.text, kMaxTextChars);
}

bool Check(const crane_msgs::lcmt_heartbeat& m, FieldCheck* c) {
  return c->NotEmpty("process", m.process) && c->MaxChars("process", m.process, kMaxNameChars) &&
         c->MaxChars("station_id", m.station_id, kMaxNameChars) &&
         c->InRange("crane_index", m.crane_index, -1, 1) && c->AtLeast("rate_hz", m.rate_hz, 0.0) &&
         c->InRange("rejected_packets", m.rejected_packets, 0, kInt64Max);
}

bool Check(const crane_msgs::lcmt_operator_command& m, FieldCheck* c) {
  constexpr double kAxisLimit = 1.0 + kAxisSlack;
  return c->NotEmpty("station_id", m.station_id) &&
         c->MaxChars("station_id", m.station_id, kMaxNameChars) &&
         c->InRange("sequence", m.sequence, 0, kInt64Max) &&
         c->InRange("crane_index", m.crane_index, 0, 1) &&
         c->Within("travel_forward", m.travel_forward, -kAxisLimit, kAxisLimit) &&
         c->Within("slew_left", m.slew_left, -kAxisLimit, kAxisLimit) &&
         c->Within("boom_up", m.boom_up, -kAxisLimit, kAxisLimit) &&
         c->Within("hoist_up", m.hoist_up, -kAxisLimit, kAxisLimit) &&
         c->Boolean("dead_man", m.dead_man) && c->Boolean("e_stop", m.e_stop) &&
         c->Boolean("e_stop_reset", m.e_stop_reset) &&
         c->Boolean("horn", m.horn) && c->Boolean("claim", m.claim) &&
         c->Boolean("release_claim", m.release_claim) &&
         c->Boolean("rigging_tie", m.rigging_tie) &&
         c->Boolean("rigging_release", m.rigging_release);
}

bool Check(const crane_msgs::lcmt_envelope& m, FieldCheck* c) {
  return c->NotEmpty("session_id", m.session_id) && c->MaxChars("session_id", m.session_id, kMaxNameChars) &&
         c->NotEmpty("sender", m.sender) && c->MaxChars("sender", m.sender, kMaxNameChars) &&
         c->InRange("counter", m.counter, 1, kInt64Max) &&
         c->CountMatches("payload_size", m.payload_size, "payload", m.payload.size(), kMaxEnvelopePayloadBytes);
}

bool Check(const crane_msgs::lcmt_instructor_command& m, FieldCheck* c) {
  return c->NotEmpty("station_id", m.station_id) && c->MaxChars("station_id", m.station_id, kMaxNameChars) &&
         c->InRange("sequence", m.sequence, 0, kInt64Max) && c->InRange("action", m.action, 1, 9) &&
         c->InRange("crane_index", m.crane_index, -1, 1) && c->Finite("values", m.values, 4) &&
         c->AtLeast("timing_s", m.timing_s[0], 0.0) && c->AtLeast("timing_s", m.timing_s[1], 0.0) &&
         c->AtLeast("timing_s", m.timing_s[2], 0.0) && c->MaxChars("text", m.text, kMaxTextChars);
}

bool Check(const crane_msgs::lcmt_input& m, FieldCheck* c) {
  constexpr double kAxisLimit = 1.0 + kAxisSlack;
  return c->InRange("journal_index", m.journal_index, 0, kInt64Max) && c->InRange("step", m.step, 0, kInt64Max) &&
         c->InRange("epoch", m.epoch, 0, kInt32Max) && c->InRange("kind", m.kind, 1, 9) &&
         c->InRange("crane_index", m.crane_index, -1, 1) && c->MaxChars("origin", m.origin, kMaxNameChars) &&
         c->Within("sticks[0]", m.sticks[0], -kAxisLimit, kAxisLimit) &&
         c->Within("sticks[1]", m.sticks[1], -kAxisLimit, kAxisLimit) &&
         c->Within("sticks[2]", m.sticks[2], -kAxisLimit, kAxisLimit) &&
         c->Within("sticks[3]", m.sticks[3], -kAxisLimit, kAxisLimit) && c->Boolean("held", m.held) &&
         c->Boolean("e_stop", m.e_stop) && c->Finite("fault_values", m.fault_values, 4) &&
         c->Finite("fault_timing_s", m.fault_timing_s, 3) && c->Boolean("automatic", m.automatic) &&
         c->Boolean("applied", m.applied) && c->MaxChars("text", m.text, kMaxTextChars);
}

bool Check(const crane_msgs::lcmt_session_notice& m, FieldCheck* c) {
  return c->InRange("sequence", m.sequence, 0, kInt64Max) && c->InRange("kind", m.kind, 1, 1) &&
         c->InRange("action", m.action, 0, 2) && c->MaxChars("text", m.text, kMaxTextChars);
}

bool Check(const crane_msgs::lcmt_world_state& m, FieldCheck* c) {
  return c->AtLeast("real_time_factor", m.real_time_factor, 0.0) &&
         c->InRange("run_state", m.run_state, 0, 3) &&
         c->MaxChars("session_id", m.session_id, kMaxNameChars) && c->InRange("epoch", m.epoch, 0, kInt32Max) &&
         c->CountMatches("num_cranes", m.num_cranes, "cranes", m.cranes.size(), kMaxCranes) &&
         CheckElements(c, "cranes", m.cranes) &&
         c->CountMatches("num_bodies", m.num_bodies, "bodies", m.bodies.size(), kMaxBodies) &&
         CheckElements(c, "bodies", m.bodies) && c->Finite("load_tilt_rad", m.load_tilt_rad) &&
         c->Finite("load_cog_world_m", m.load_cog_world_m, 3) &&
         c->AtLeast("load_speed_m_s", m.load_speed_m_s, 0.0) &&
         c->Finite("load_clearance_m", m.load_clearance_m) &&
         c->Within("load_supported_fraction", m.load_supported_fraction, 0.0, 1.0) &&
         c->Within("wind_world_m_s[0]", m.wind_world_m_s[0], -150.0, 150.0) &&
         c->Within("wind_world_m_s[1]", m.wind_world_m_s[1], -150.0, 150.0) &&
         c->Within("wind_world_m_s[2]", m.wind_world_m_s[2], -150.0, 150.0) &&
         c->CountMatches("num_alarms", m.num_alarms, "alarms", m.alarms.size(), kMaxAlarms) &&
         CheckElements(c, "alarms", m.alarms) &&
         c->CountMatches("num_clearances", m.num_clearances, "clearances", m.clearances.size(), kMaxClearances) &&
         CheckElements(c, "clearances", m.clearances);
}

bool Check(const crane_msgs::lcmt_scene_description& m, FieldCheck* c) {
  return c->InRange("chunk_count", m.chunk_count, 1, kInt32Max) &&
         c->InRange("chunk_index", m.chunk_index, 0, int64_t{m.chunk_count} - 1) &&
         c->InRange("total_elements", m.total_elements, m.num_elements, kInt32Max) &&
         c->CountMatches("num_cranes", m.num_cranes, "cranes", m.cranes.size(), kMaxCranes) &&
         CheckElements(c, "cranes", m.cranes) &&
         c->AtLeast("load_length_m", m.load_length_m, 0.0) &&
         c->AtLeast("load_diameter_m", m.load_diameter_m, 0.0) &&
         c->Finite("foundation_world_m", m.foundation_world_m, 3) &&
         c->Finite("foundation_size_m", m.foundation_size_m, 3) &&
         c->CountMatches("num_saddles", m.num_saddles, "saddle_center_world_m",
                         m.saddle_center_world_m.size(), kMaxSaddles) &&
         c->CountMatches("num_saddles", m.num_saddles, "saddle_size_m", m.saddle_size_m.size(),
                         kMaxSaddles) &&
         CheckRows(c, "saddle_center_world_m", m.saddle_center_world_m) &&
         CheckRows(c, "saddle_size_m", m.saddle_size_m) &&
         c->CountMatches("num_elements", m.num_elements, "elements", m.elements.size(),
                         kMaxElementsPerChunk) &&
         CheckElements(c, "elements", m.elements);
}

}  // namespace rig::transport::internal
