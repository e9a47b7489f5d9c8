#include "transport/testing/sample_messages.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "crane_msgs/lcmt_alarm.hpp"
#include "crane_msgs/lcmt_body_pose.hpp"
#include "crane_msgs/lcmt_clearance.hpp"
#include "crane_msgs/lcmt_crane_geometry.hpp"
#include "crane_msgs/lcmt_crane_state.hpp"
#include "crane_msgs/lcmt_envelope.hpp"
#include "crane_msgs/lcmt_instructor_command.hpp"
#include "crane_msgs/lcmt_input.hpp"
#include "crane_msgs/lcmt_session_notice.hpp"
#include "crane_msgs/lcmt_heartbeat.hpp"
#include "crane_msgs/lcmt_operator_command.hpp"
#include "crane_msgs/lcmt_scene_description.hpp"
#include "crane_msgs/lcmt_steel_element.hpp"
#include "crane_msgs/lcmt_world_state.hpp"
#include "transport/safe_decode.h"

namespace rig::transport::testing {
namespace {

using namespace crane_msgs;

// Deterministic values: std::mt19937 is specified bit for bit, the std distributions are not.
class Values {
 public:
  explicit Values(uint32_t seed) : engine_(seed) {}
  double Real(double low, double high) {
    return low + (high - low) * (static_cast<double>(engine_()) / 4294967296.0);
  }
  int Int(int low, int high) {  // inclusive
    return low + static_cast<int>(engine_() % static_cast<uint32_t>(high - low + 1));
  }
  template <typename F>
  void Fill(F* values, int count, double low, double high) {
    for (int i = 0; i < count; ++i) values[i] = static_cast<F>(Real(low, high));
  }

 private:
  std::mt19937 engine_;
};

std::string Name(const char* stem, int length) {
  std::string name = stem;
  name.resize(static_cast<size_t>(length), 'x');
  return name;
}

void Fill(lcmt_body_pose* m, Values* v, int id) {
  m->id = static_cast<int16_t>(id);
  m->kind = static_cast<int8_t>(v->Int(0, 3));
  m->crane_index = static_cast<int8_t>(v->Int(-1, 1));
  v->Fill(m->position_m, 3, -50.0, 50.0);
  double q[4], norm = 0.0;
  for (double& c : q) {
    c = v->Real(-1.0, 1.0);
    norm += c * c;
  }
  norm = std::sqrt(norm) + 1e-9;
  for (int i = 0; i < 4; ++i) m->quaternion_wxyz[i] = static_cast<float>(q[i] / norm);
  if (norm < 0.1) m->quaternion_wxyz[0] = 1.0f;  // vanishingly rare; keep it a unit quaternion
}

void Fill(lcmt_steel_element* m, Values* v, int id) {
  m->id = id;
  m->kind = static_cast<int8_t>(v->Int(0, 2));
  v->Fill(m->start_m, 3, -40.0, 40.0);
  v->Fill(m->end_m, 3, -40.0, 40.0);
  m->depth_m = static_cast<float>(v->Real(0.2, 0.9));
  m->width_m = static_cast<float>(v->Real(0.2, 0.5));
}

void Fill(lcmt_crane_geometry* m, Values* v, const std::string& name) {
  m->name = name;
  v->Fill(m->base_world_m, 3, -30.0, 30.0);
  m->heading_rad = v->Real(-3.1, 3.1);
  m->d1_m = v->Real(1.0, 3.0);
  m->a2_m = v->Real(0.5, 2.0);
  m->d3_m = v->Real(-0.5, 0.5);
  m->boom_length_m = v->Real(30.0, 90.0);
  m->track_length_m = v->Real(6.0, 10.0);
  m->track_gauge_m = v->Real(4.0, 7.0);
  v->Fill(m->hook_block_size_m, 3, 0.5, 1.5);
  m->spreader_length_m = v->Real(0.0, 8.0);
  m->sling_length_m = v->Real(2.0, 6.0);
}

void Fill(lcmt_crane_state* m, Values* v, const std::string& name, int index) {
  m->utime = v->Int(0, 1 << 30);
  m->name = name;
  m->crane_index = static_cast<int8_t>(index);
  m->travel_m = v->Real(-5.0, 5.0);
  m->slew_rad = v->Real(-3.1, 3.1);
  m->luff_rad = v->Real(0.1, 1.4);
  m->rope_length_m = v->Real(5.0, 60.0);
  m->travel_rate_m_s = v->Real(-0.3, 0.3);
  m->slew_rate_rad_s = v->Real(-0.05, 0.05);
  m->luff_rate_rad_s = v->Real(-0.02, 0.02);
  m->rope_rate_m_s = v->Real(-0.5, 0.5);
  v->Fill(m->base_world_m, 3, -30.0, 30.0);
  m->heading_rad = v->Real(-3.1, 3.1);
  v->Fill(m->boom_tip_world_m, 3, -60.0, 60.0);
  m->boom_angle_rad = v->Real(0.2, 1.4);
  m->working_radius_m = v->Real(5.0, 60.0);
  v->Fill(m->hook_world_m, 3, -60.0, 60.0);
  m->cable_angle_rad = v->Real(0.0, 0.05);
  m->hook_load_n = v->Real(1e4, 1e6);
  m->rated_capacity_n = v->Real(1e5, 2e6);
  m->capacity_pct = 100.0 * m->hook_load_n / m->rated_capacity_n;
  m->dynamic_capacity_pct = m->capacity_pct * 1.01;
  m->lmi_rated = 1;
  m->lmi_state = static_cast<int8_t>(v->Int(0, 2));
  m->lmi_blocked_mask = v->Int(0, 255);
  m->tandem_ok = static_cast<int8_t>(v->Int(0, 1));
  m->rigging_attached = static_cast<int8_t>(v->Int(0, 4));
  m->sling_tension_n[0] = 6.2e5;
  m->sling_tension_n[1] = 5.9e5;
  m->control_state = static_cast<int8_t>(v->Int(0, 5));
  m->interlock_mask = static_cast<int8_t>(v->Int(0, 15));
  // As long as the name (the largest message has both at kMaxNameChars), at least "station-b".
  m->owner_station = Name("station-b", std::max(9, static_cast<int>(name.size())));
  // The presser list scales with the names: kMaxStationListChars in the largest message.
  m->e_stop_station = Name("station-a, station-b",
                           std::max(20, static_cast<int>(name.size()) * kMaxStationListChars / kMaxNameChars));
}

void Fill(lcmt_alarm* m, Values* v, int text_chars, int name_chars) {
  m->utime = v->Int(0, 1 << 30);
  m->code = static_cast<int8_t>(v->Int(1, 8));
  m->severity = static_cast<int8_t>(v->Int(0, 2));
  m->crane_index = static_cast<int8_t>(v->Int(-1, 1));
  m->object_a = Name("main/hook", name_chars);
  m->object_b = Name("steel/1234", name_chars);
  v->Fill(m->position_m, 3, -40.0, 40.0);
  m->value = static_cast<float>(v->Real(0.0, 120.0));
  m->text = Name("collision between hook block and beam", text_chars);
}

void Fill(lcmt_clearance* m, Values* v, int name_chars) {
  m->part = Name("main/rope", name_chars);
  m->crane_index = static_cast<int8_t>(v->Int(-1, 1));
  m->nearest = Name("steel/1234 (column)", name_chars);
  m->nearest_kind = static_cast<int8_t>(v->Int(0, 2));
  m->distance_m = v->Real(0.0, 20.0);
  v->Fill(m->point_part_m, 3, -40.0, 40.0);
  v->Fill(m->point_nearest_m, 3, -40.0, 40.0);
  m->level = static_cast<int8_t>(v->Int(0, 2));
}

lcmt_world_state World(Values* v, int bodies, int alarms, int clearances, int name_chars, int text_chars) {
  lcmt_world_state m{};
  m.utime = v->Int(0, 1 << 30);
  m.step = v->Int(0, 1 << 30);
  m.real_time_factor = v->Real(0.9, 1.1);
  m.run_state = static_cast<int8_t>(v->Int(0, 3));
  m.session_id = Name("session0", name_chars);
  m.boot_id = v->Int(1, 1 << 30);
  m.epoch = v->Int(0, 5);
  m.num_cranes = 2;
  m.cranes.resize(2);
  Fill(&m.cranes[0], v, Name("main", name_chars), 0);
  Fill(&m.cranes[1], v, Name("tail", name_chars), 1);
  m.num_bodies = static_cast<int16_t>(bodies);
  m.bodies.resize(static_cast<size_t>(bodies));
  for (int i = 0; i < bodies; ++i) Fill(&m.bodies[i], v, i);
  m.load_tilt_rad = v->Real(0.0, 1.5);
  v->Fill(m.load_cog_world_m, 3, -20.0, 20.0);
  m.load_speed_m_s = v->Real(0.0, 0.5);
  m.load_clearance_m = v->Real(-0.1, 15.0);
  m.load_supported_fraction = v->Real(0.0, 1.0);
  v->Fill(m.wind_world_m_s, 3, -20.0, 20.0);
  m.num_alarms = static_cast<int8_t>(alarms);
  m.alarms.resize(static_cast<size_t>(alarms));
  for (auto& alarm : m.alarms) Fill(&alarm, v, text_chars, name_chars);
  m.num_clearances = static_cast<int8_t>(clearances);
  m.clearances.resize(static_cast<size_t>(clearances));
  for (auto& c : m.clearances) Fill(&c, v, name_chars);
  return m;
}

lcmt_scene_description Scene(Values* v, int saddles, int elements, int name_chars) {
  lcmt_scene_description m{};
  m.utime = v->Int(0, 1 << 30);
  m.scene_hash = 0x5eed0000 + v->Int(0, 1000);
  m.chunk_count = 2;
  m.chunk_index = 1;
  m.num_cranes = 2;
  m.cranes.resize(2);
  Fill(&m.cranes[0], v, Name("main", name_chars));
  Fill(&m.cranes[1], v, Name("tail", name_chars));
  m.load_length_m = v->Real(10.0, 30.0);
  m.load_diameter_m = v->Real(2.0, 5.0);
  v->Fill(m.foundation_world_m, 3, -5.0, 5.0);
  v->Fill(m.foundation_size_m, 3, 3.0, 8.0);
  m.num_saddles = static_cast<int8_t>(saddles);
  m.saddle_center_world_m.assign(static_cast<size_t>(saddles), std::vector<double>(3));
  m.saddle_size_m.assign(static_cast<size_t>(saddles), std::vector<double>(3));
  for (int i = 0; i < saddles; ++i) {
    v->Fill(m.saddle_center_world_m[i].data(), 3, -20.0, 20.0);
    v->Fill(m.saddle_size_m[i].data(), 3, 0.5, 3.0);
  }
  m.num_elements = elements;
  m.total_elements = 2 * elements;
  m.elements.resize(static_cast<size_t>(elements));
  for (int i = 0; i < elements; ++i) Fill(&m.elements[i], v, 1000 + i);
  return m;
}

lcmt_heartbeat Heartbeat(Values* v, int name_chars) {
  lcmt_heartbeat m{};
  m.utime = v->Int(0, 1 << 30);
  m.process = Name("physics-proc", name_chars);
  m.station_id = Name("station-a", name_chars);
  m.crane_index = static_cast<int8_t>(v->Int(-1, 1));
  m.rate_hz = static_cast<float>(v->Real(59.0, 61.0));
  m.rejected_packets = v->Int(0, 100);
  return m;
}

lcmt_operator_command Command(Values* v, int name_chars) {
  lcmt_operator_command m{};
  m.utime = v->Int(0, 1 << 30);
  m.sequence = v->Int(0, 1 << 30);
  m.station_id = Name("station-a", name_chars);
  m.crane_index = static_cast<int8_t>(v->Int(0, 1));
  m.travel_forward = static_cast<float>(v->Real(-1.0, 1.0));
  m.slew_left = static_cast<float>(v->Real(-1.0, 1.0));
  m.boom_up = static_cast<float>(v->Real(-1.0, 1.0));
  m.hoist_up = 1.0f + static_cast<float>(kAxisSlack) / 2;  // inside the slack: accepted
  m.dead_man = 1;
  m.claim = static_cast<int8_t>(v->Int(0, 1));
  m.rigging_tie = static_cast<int8_t>(v->Int(0, 1));
  return m;
}

lcmt_envelope Envelope(Values* v, int name_chars, int payload_bytes) {
  lcmt_envelope m{};
  m.utime = v->Int(0, 1 << 30);
  m.session_id = Name("session0", name_chars);
  m.sender = Name("station-a", name_chars);
  m.counter = v->Int(1, 1 << 30);
  m.payload_size = payload_bytes;
  m.payload.resize(static_cast<size_t>(payload_bytes));
  for (auto& b : m.payload) b = static_cast<uint8_t>(v->Int(0, 255));
  for (auto& b : m.signature) b = static_cast<uint8_t>(v->Int(0, 255));
  return m;
}

lcmt_instructor_command Instructor(Values* v, int name_chars, int text_chars) {
  lcmt_instructor_command m{};
  m.utime = v->Int(0, 1 << 30);
  m.sequence = v->Int(0, 1 << 30);
  m.station_id = Name("instructor", name_chars);
  m.action = static_cast<int8_t>(v->Int(1, 9));
  m.crane_index = static_cast<int8_t>(v->Int(-1, 1));
  m.argument = v->Int(0, 100);
  v->Fill(m.values, 4, -10.0, 10.0);
  v->Fill(m.timing_s, 3, 0.0, 30.0);
  m.text = Name("fault", text_chars);
  return m;
}

lcmt_input JournalEntry(Values* v, int name_chars, int text_chars) {
  lcmt_input m{};
  m.utime = v->Int(0, 1 << 30);
  m.journal_index = v->Int(0, 1 << 30);
  m.boot_id = v->Int(1, 1 << 30);
  m.step = v->Int(0, 1 << 30);
  m.epoch = v->Int(0, 5);
  m.kind = static_cast<int8_t>(v->Int(1, 9));
  m.crane_index = static_cast<int8_t>(v->Int(-1, 1));
  m.origin = Name("station-a", name_chars);
  v->Fill(m.sticks, 4, -1.0, 1.0);
  m.held = static_cast<int8_t>(v->Int(0, 1));
  m.e_stop = static_cast<int8_t>(v->Int(0, 1));
  m.argument = v->Int(0, 9);
  v->Fill(m.fault_values, 4, -10.0, 10.0);
  v->Fill(m.fault_timing_s, 3, 0.0, 30.0);
  m.automatic = static_cast<int8_t>(v->Int(0, 1));
  m.applied = static_cast<int8_t>(v->Int(0, 1));
  m.result = v->Int(0, 20);
  m.text = Name("refused", text_chars);
  return m;
}

lcmt_session_notice Notice(Values* v, int text_chars) {
  lcmt_session_notice m{};
  m.utime = v->Int(0, 1 << 30);
  m.sequence = v->Int(0, 1 << 30);
  m.kind = 1;
  m.action = static_cast<int8_t>(v->Int(0, 2));
  m.text = Name("recording failed", text_chars);
  return m;
}

// Overloads selected by the message type; SampleMessage / LargestMessage dispatch to them.
void Sample(lcmt_body_pose* m, Values* v) { Fill(m, v, 7); }
void Sample(lcmt_steel_element* m, Values* v) { Fill(m, v, 1234); }
void Sample(lcmt_crane_geometry* m, Values* v) { Fill(m, v, "main"); }
void Sample(lcmt_crane_state* m, Values* v) { Fill(m, v, "tail", 1); }
void Sample(lcmt_alarm* m, Values* v) { Fill(m, v, 30, 10); }
void Sample(lcmt_clearance* m, Values* v) { Fill(m, v, 9); }
void Sample(lcmt_world_state* m, Values* v) { *m = World(v, 3, 2, 3, 4, 20); }
void Sample(lcmt_scene_description* m, Values* v) { *m = Scene(v, 2, 4, 4); }
void Sample(lcmt_heartbeat* m, Values* v) { *m = Heartbeat(v, 9); }
void Sample(lcmt_operator_command* m, Values* v) { *m = Command(v, 9); }
void Sample(lcmt_envelope* m, Values* v) { *m = Envelope(v, 12, 40); }
void Sample(lcmt_instructor_command* m, Values* v) { *m = Instructor(v, 10, 12); }
void Sample(lcmt_session_notice* m, Values* v) { *m = Notice(v, 30); }
void Sample(lcmt_input* m, Values* v) { *m = JournalEntry(v, 9, 12); }

// Fixed-size types have nothing to grow: their sample is their largest message.
void Largest(lcmt_body_pose* m, Values* v) { Sample(m, v); }
void Largest(lcmt_steel_element* m, Values* v) { Sample(m, v); }
void Largest(lcmt_crane_geometry* m, Values* v) { Fill(m, v, Name("main", kMaxNameChars)); }
void Largest(lcmt_crane_state* m, Values* v) { Fill(m, v, Name("main", kMaxNameChars), 0); }
void Largest(lcmt_alarm* m, Values* v) { Fill(m, v, kMaxTextChars, kMaxNameChars); }
void Largest(lcmt_clearance* m, Values* v) { Fill(m, v, kMaxNameChars); }
void Largest(lcmt_world_state* m, Values* v) {
  *m = World(v, kMaxBodies, kMaxAlarms, kMaxClearances, kMaxNameChars, kMaxTextChars);
}
void Largest(lcmt_scene_description* m, Values* v) {
  *m = Scene(v, kMaxSaddles, kMaxElementsPerChunk, kMaxNameChars);
}
void Largest(lcmt_heartbeat* m, Values* v) { *m = Heartbeat(v, kMaxNameChars); }
void Largest(lcmt_operator_command* m, Values* v) { *m = Command(v, kMaxNameChars); }
void Largest(lcmt_envelope* m, Values* v) { *m = Envelope(v, kMaxNameChars, kMaxEnvelopePayloadBytes); }
void Largest(lcmt_instructor_command* m, Values* v) { *m = Instructor(v, kMaxNameChars, kMaxTextChars); }
void Largest(lcmt_session_notice* m, Values* v) { *m = Notice(v, kMaxTextChars); }
void Largest(lcmt_input* m, Values* v) { *m = JournalEntry(v, kMaxNameChars, kMaxTextChars); }

}  // namespace

template <class T>
T SampleMessage(uint32_t seed) {
  Values values(seed);
  T message{};
  Sample(&message, &values);
  return message;
}

template <class T>
T LargestMessage() {
  Values values(1);
  T message{};
  Largest(&message, &values);
  return message;
}

template <class T>
std::vector<uint8_t> Encode(const T& message) {
  std::vector<uint8_t> bytes(static_cast<size_t>(message.getEncodedSize()));
  const int written = message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  if (written != static_cast<int>(bytes.size())) {
    std::fprintf(stderr, "rig_transport testing: encoding %s failed (%d)\n", T::getTypeName(),
                 written);
    std::abort();
  }
  return bytes;
}

#define RIG_TRANSPORT_INSTANTIATE(Type)                    \
  template Type SampleMessage<Type>(uint32_t);              \
  template Type LargestMessage<Type>();                     \
  template std::vector<uint8_t> Encode<Type>(const Type&);

RIG_TRANSPORT_INSTANTIATE(lcmt_alarm)
RIG_TRANSPORT_INSTANTIATE(lcmt_body_pose)
RIG_TRANSPORT_INSTANTIATE(lcmt_clearance)
RIG_TRANSPORT_INSTANTIATE(lcmt_crane_geometry)
RIG_TRANSPORT_INSTANTIATE(lcmt_crane_state)
RIG_TRANSPORT_INSTANTIATE(lcmt_envelope)
RIG_TRANSPORT_INSTANTIATE(lcmt_instructor_command)
RIG_TRANSPORT_INSTANTIATE(lcmt_session_notice)
RIG_TRANSPORT_INSTANTIATE(lcmt_input)
RIG_TRANSPORT_INSTANTIATE(lcmt_heartbeat)
RIG_TRANSPORT_INSTANTIATE(lcmt_operator_command)
RIG_TRANSPORT_INSTANTIATE(lcmt_scene_description)
RIG_TRANSPORT_INSTANTIATE(lcmt_steel_element)
RIG_TRANSPORT_INSTANTIATE(lcmt_world_state)

#undef RIG_TRANSPORT_INSTANTIATE

}  // namespace rig::transport::testing
