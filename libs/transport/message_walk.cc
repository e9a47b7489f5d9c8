// Wire-format walkers, one per crane_msgs type, in the field order of lcmtypes/*.lcm.
// Widths: int8/boolean 1, int16 2, int32/float 4, int64/double 8 bytes; a fixed array is
// width * length; a string is an int32 length (NUL included) then the bytes. Variable arrays are
// preceded by their count field (declared earlier in the struct).
//
// These never allocate on a valid packet: the field path is a stack of borrowed C strings.
#include "transport/message_rules.h"

namespace rig::transport::internal {
namespace {

// Walks `count` elements of nested type E as array `array`.
template <typename E>
bool WalkElements(WireWalk* walk, const char* array, int64_t count) {
  for (int64_t i = 0; i < count; ++i) {
    PathScope scope(walk->path(), array, i);
    if (!Walk(static_cast<const E*>(nullptr), walk)) return false;
  }
  return true;
}

}  // namespace

int64_t MaxEncodedSize(const crane_msgs::lcmt_body_pose*) { return 64; }            // 40 used
int64_t MaxEncodedSize(const crane_msgs::lcmt_steel_element*) { return 64; }        // 45 used
int64_t MaxEncodedSize(const crane_msgs::lcmt_crane_geometry*) { return 256; }      // <= 197
int64_t MaxEncodedSize(const crane_msgs::lcmt_crane_state*) { return 768; }         // <= 617
int64_t MaxEncodedSize(const crane_msgs::lcmt_alarm*) { return 1024; }              // <= 434
int64_t MaxEncodedSize(const crane_msgs::lcmt_clearance*) { return 256; }           // <= 173
int64_t MaxEncodedSize(const crane_msgs::lcmt_heartbeat*) { return 512; }           // <= 167
int64_t MaxEncodedSize(const crane_msgs::lcmt_operator_command*) { return 512; }    // <= 118
int64_t MaxEncodedSize(const crane_msgs::lcmt_world_state*) { return 32 * 1024; }
int64_t MaxEncodedSize(const crane_msgs::lcmt_envelope*) { return kMaxEnvelopePayloadBytes + 512; }
int64_t MaxEncodedSize(const crane_msgs::lcmt_instructor_command*) { return 1024; }  // <= 406
int64_t MaxEncodedSize(const crane_msgs::lcmt_input*) { return 1024; }              // <= 467
int64_t MaxEncodedSize(const crane_msgs::lcmt_session_notice*) { return 512; }       // <= 279   // <= 22611
// One scene chunk: 1500 elements of 37 bytes plus the cranes and saddles, <= 56373 bytes.
int64_t MaxEncodedSize(const crane_msgs::lcmt_scene_description*) { return 64 * 1024; }

bool Walk(const crane_msgs::lcmt_body_pose*, WireWalk* w) {
  return w->Fixed("id", 2) && w->Fixed("kind", 1) && w->Fixed("crane_index", 1) &&
         w->Fixed("position_m", 3 * 4) && w->Fixed("quaternion_wxyz", 4 * 4);
}

bool Walk(const crane_msgs::lcmt_steel_element*, WireWalk* w) {
  return w->Fixed("id", 4) && w->Fixed("kind", 1) && w->Fixed("start_m", 3 * 4) &&
         w->Fixed("end_m", 3 * 4) && w->Fixed("depth_m", 4) && w->Fixed("width_m", 4);
}

bool Walk(const crane_msgs::lcmt_clearance*, WireWalk* w) {
  return w->String("part", kMaxNameChars) && w->Fixed("crane_index", 1) && w->String("nearest", kMaxNameChars) &&
         w->Fixed("nearest_kind", 1) && w->Fixed("distance_m", 8) && w->Fixed("point_part_m", 3 * 4) &&
         w->Fixed("point_nearest_m", 3 * 4) && w->Fixed("level", 1);
}

bool Walk(const crane_msgs::lcmt_crane_geometry*, WireWalk* w) {
  return w->String("name", kMaxNameChars) && w->Fixed("base_world_m", 3 * 8) &&
         w->Fixed("heading_rad", 8) && w->Fixed("d1_m", 8) && w->Fixed("a2_m", 8) &&
         w->Fixed("d3_m", 8) && w->Fixed("boom_length_m", 8) && w->Fixed("track_length_m", 8) &&
         w->Fixed("track_gauge_m", 8) && w->Fixed("hook_block_size_m", 3 * 8) &&
         w->Fixed("spreader_length_m", 8) && w->Fixed("sling_length_m", 8);
}

bool Walk(const crane_msgs::lcmt_crane_state*, WireWalk* w) {
  return w->Fixed("utime", 8) && w->String("name", kMaxNameChars) &&
         w->Fixed("crane_index", 1) && w->Fixed("travel_m", 8) && w->Fixed("slew_rad", 8) &&
         w->Fixed("luff_rad", 8) && w->Fixed("rope_length_m", 8) &&
         w->Fixed("travel_rate_m_s", 8) && w->Fixed("slew_rate_rad_s", 8) &&
         w->Fixed("luff_rate_rad_s", 8) && w->Fixed("rope_rate_m_s", 8) &&
         w->Fixed("base_world_m", 3 * 8) && w->Fixed("heading_rad", 8) &&
         w->Fixed("boom_tip_world_m", 3 * 8) && w->Fixed("boom_angle_rad", 8) &&
         w->Fixed("working_radius_m", 8) && w->Fixed("hook_world_m", 3 * 8) &&
         w->Fixed("cable_angle_rad", 8) && w->Fixed("hook_load_n", 8) &&
         w->Fixed("rated_capacity_n", 8) && w->Fixed("capacity_pct", 8) &&
         w->Fixed("dynamic_capacity_pct", 8) && w->Fixed("lmi_rated", 1) &&
         w->Fixed("lmi_state", 1) && w->Fixed("lmi_blocked_mask", 4) &&
         w->Fixed("tandem_ok", 1) && w->Fixed("rigging_attached", 1) && w->Fixed("sling_tension_n", 2 * 8) &&
         w->Fixed("control_state", 1) && w->Fixed("interlock_mask", 1) &&
         w->String("owner_station", kMaxNameChars) && w->String("e_stop_station", kMaxStationListChars);
}

bool Walk(const crane_msgs::lcmt_alarm*, WireWalk* w) {
  return w->Fixed("utime", 8) && w->Fixed("code", 1) && w->Fixed("severity", 1) &&
         w->Fixed("crane_index", 1) && w->String("object_a", kMaxNameChars) &&
         w->String("object_b", kMaxNameChars) && w->Fixed("position_m", 3 * 4) &&
         w->Fixed("value", 4) && w->String("text", kMaxTextChars);
}

bool Walk(const crane_msgs::lcmt_heartbeat*, WireWalk* w) {
  return w->Fixed("utime", 8) && w->String("process", kMaxNameChars) &&
         w->String("station_id", kMaxNameChars) && w->Fixed("crane_index", 1) &&
         w->Fixed("rate_hz", 4) && w->Fixed("rejected_packets", 8);
}

bool Walk(const crane_msgs::lcmt_operator_command*, WireWalk* w) {
  return w->Fixed("utime", 8) && w->Fixed("sequence", 8) &&
         w->String("station_id", kMaxNameChars) && w->Fixed("crane_index", 1) &&
         w->Fixed("travel_forward", 4) && w->Fixed("slew_left", 4) && w->Fixed("boom_up", 4) &&
         w->Fixed("hoist_up", 4) && w->Fixed("dead_man", 1) && w->Fixed("e_stop", 1) &&
         w->Fixed("e_stop_reset", 1) && w->Fixed("horn", 1) && w->Fixed("claim", 1) && w->Fixed("release_claim", 1) &&
         w->Fixed("rigging_tie", 1) && w->Fixed("rigging_release", 1);
}

bool Walk(const crane_msgs::lcmt_envelope*, WireWalk* w) {
  int64_t payload_size = 0;
  return w->Fixed("utime", 8) && w->String("session_id", kMaxNameChars) &&
         w->String("sender", kMaxNameChars) && w->Fixed("counter", 8) &&
         w->Count("payload_size", 4, kMaxEnvelopePayloadBytes, 1, &payload_size) &&
         w->Fixed("payload", payload_size) && w->Fixed("signature", 64);
}

bool Walk(const crane_msgs::lcmt_instructor_command*, WireWalk* w) {
  return w->Fixed("utime", 8) && w->Fixed("sequence", 8) && w->String("station_id", kMaxNameChars) &&
         w->Fixed("action", 1) && w->Fixed("crane_index", 1) && w->Fixed("argument", 4) &&
         w->Fixed("values", 4 * 8) && w->Fixed("timing_s", 3 * 8) && w->String("text", kMaxTextChars);
}

bool Walk(const crane_msgs::lcmt_input*, WireWalk* w) {
  return w->Fixed("utime", 8) && w->Fixed("journal_index", 8) && w->Fixed("boot_id", 8) && w->Fixed("step", 8) &&
         w->Fixed("epoch", 4) && w->Fixed("kind", 1) && w->Fixed("crane_index", 1) &&
         w->String("origin", kMaxNameChars) && w->Fixed("sticks", 4 * 4) && w->Fixed("held", 1) &&
         w->Fixed("e_stop", 1) && w->Fixed("argument", 4) && w->Fixed("fault_values", 4 * 8) &&
         w->Fixed("fault_timing_s", 3 * 8) && w->Fixed("automatic", 1) && w->Fixed("applied", 1) &&
         w->Fixed("result", 4) && w->String("text", kMaxTextChars);
}

bool Walk(const crane_msgs::lcmt_session_notice*, WireWalk* w) {
  return w->Fixed("utime", 8) && w->Fixed("sequence", 8) && w->Fixed("kind", 1) && w->Fixed("action", 1) &&
         w->String("text", kMaxTextChars);
}

bool Walk(const crane_msgs::lcmt_world_state*, WireWalk* w) {
  using crane_msgs::lcmt_alarm;
  using crane_msgs::lcmt_body_pose;
  using crane_msgs::lcmt_clearance;
  using crane_msgs::lcmt_crane_state;
  int64_t num_cranes = 0, num_bodies = 0, num_alarms = 0, num_clearances = 0;
  return w->Fixed("utime", 8) && w->Fixed("step", 8) && w->Fixed("real_time_factor", 8) &&
         w->Fixed("run_state", 1) && w->String("session_id", kMaxNameChars) && w->Fixed("boot_id", 8) &&
         w->Fixed("epoch", 4) &&
         w->Count("num_cranes", 1, kMaxCranes, MinWireSize<lcmt_crane_state>(), &num_cranes) &&
         WalkElements<lcmt_crane_state>(w, "cranes", num_cranes) &&
         w->Count("num_bodies", 2, kMaxBodies, MinWireSize<lcmt_body_pose>(), &num_bodies) &&
         WalkElements<lcmt_body_pose>(w, "bodies", num_bodies) &&
         w->Fixed("load_tilt_rad", 8) && w->Fixed("load_cog_world_m", 3 * 8) &&
         w->Fixed("load_speed_m_s", 8) && w->Fixed("load_clearance_m", 8) &&
         w->Fixed("load_supported_fraction", 8) && w->Fixed("wind_world_m_s", 3 * 8) &&
         w->Count("num_alarms", 1, kMaxAlarms, MinWireSize<lcmt_alarm>(), &num_alarms) &&
         WalkElements<lcmt_alarm>(w, "alarms", num_alarms) &&
         w->Count("num_clearances", 1, kMaxClearances, MinWireSize<lcmt_clearance>(), &num_clearances) &&
         WalkElements<lcmt_clearance>(w, "clearances", num_clearances);
}

bool Walk(const crane_msgs::lcmt_scene_description*, WireWalk* w) {
  using crane_msgs::lcmt_crane_geometry;
  using crane_msgs::lcmt_steel_element;
  constexpr int64_t kSaddleRowBytes = 3 * 8;  // one row of double[num_saddles][3]
  int64_t num_cranes = 0, num_saddles = 0, num_elements = 0;
  return w->Fixed("utime", 8) && w->Fixed("scene_hash", 8) && w->Fixed("chunk_index", 4) &&
         w->Fixed("chunk_count", 4) && w->Fixed("total_elements", 4) &&
         w->Count("num_cranes", 1, kMaxCranes, MinWireSize<lcmt_crane_geometry>(), &num_cranes) &&
         WalkElements<lcmt_crane_geometry>(w, "cranes", num_cranes) &&
         w->Fixed("load_length_m", 8) && w->Fixed("load_diameter_m", 8) &&
         w->Fixed("foundation_world_m", 3 * 8) && w->Fixed("foundation_size_m", 3 * 8) &&
         // num_saddles counts two arrays: saddle_center_world_m then saddle_size_m.
         w->Count("num_saddles", 1, kMaxSaddles, 2 * kSaddleRowBytes, &num_saddles) &&
         w->Fixed("saddle_center_world_m", num_saddles * kSaddleRowBytes) &&
         w->Fixed("saddle_size_m", num_saddles * kSaddleRowBytes) &&
         w->Count("num_elements", 4, kMaxElementsPerChunk, MinWireSize<lcmt_steel_element>(),
                  &num_elements) &&
         WalkElements<lcmt_steel_element>(w, "elements", num_elements);
}

}  // namespace rig::transport::internal
