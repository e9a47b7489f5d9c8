#include "transport/testing/hostile_packets.h"

#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "crane_msgs/lcmt_alarm.hpp"
#include "crane_msgs/lcmt_body_pose.hpp"
#include "crane_msgs/lcmt_clearance.hpp"
#include "crane_msgs/lcmt_crane_geometry.hpp"
#include "crane_msgs/lcmt_crane_state.hpp"
#include "crane_msgs/lcmt_envelope.hpp"
#include "crane_msgs/lcmt_heartbeat.hpp"
#include "crane_msgs/lcmt_instructor_command.hpp"
#include "crane_msgs/lcmt_input.hpp"
#include "crane_msgs/lcmt_session_notice.hpp"
#include "crane_msgs/lcmt_operator_command.hpp"
#include "crane_msgs/lcmt_scene_description.hpp"
#include "crane_msgs/lcmt_steel_element.hpp"
#include "crane_msgs/lcmt_world_state.hpp"
#include "transport/testing/sample_messages.h"

namespace rig::transport::testing {

const char* HostileKindName(HostileKind kind) {
  switch (kind) {
    case HostileKind::kNegativeLength: return "negative_length";
    case HostileKind::kHugeLength: return "huge_length";
    case HostileKind::kOverflowLength: return "overflow_length";
    case HostileKind::kZeroStringLength: return "zero_string_length";
    case HostileKind::kMissingNul: return "missing_nul";
    case HostileKind::kEmbeddedNul: return "embedded_nul";
    case HostileKind::kTruncated: return "truncated";
    case HostileKind::kTrailingBytes: return "trailing_bytes";
    case HostileKind::kWrongFingerprint: return "wrong_fingerprint";
    case HostileKind::kRandomBytes: return "random_bytes";
    case HostileKind::kRandomBody: return "random_body";
    case HostileKind::kGarbage60k: return "garbage_60k";
    case HostileKind::kOversize: return "oversize";
    case HostileKind::kNonFinite: return "non_finite";
    case HostileKind::kOutOfRange: return "out_of_range";
  }
  return "unknown";
}

namespace {

using namespace crane_msgs;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A value mutation of a valid message and the rejection it must cause.
template <class T>
struct Mutation {
  const char* field;
  DecodeError expected;
  std::function<void(T*)> apply;
};

template <class T>
using Mutations = std::vector<Mutation<T>>;

// NaN poses, joints and rates; out-of-range enums, indices and operator axes. Fields are chosen
// across nesting levels so that the detail's path (e.g. "bodies[1].position_m[2]") is checked.
void AddMutations(Mutations<lcmt_body_pose>* out) {
  *out = {{"position_m[1]", DecodeError::kNonFinite, [](auto* m) { m->position_m[1] = kNaN; }},
          {"quaternion_wxyz[3]", DecodeError::kNonFinite,
           [](auto* m) { m->quaternion_wxyz[3] = kInf; }},
          {"quaternion_wxyz", DecodeError::kOutOfRange,
           [](auto* m) { for (float& c : m->quaternion_wxyz) c = 0.0f; }},
          {"kind", DecodeError::kOutOfRange, [](auto* m) { m->kind = 9; }},
          {"crane_index", DecodeError::kOutOfRange, [](auto* m) { m->crane_index = 2; }}};
}
void AddMutations(Mutations<lcmt_steel_element>* out) {
  *out = {{"end_m[2]", DecodeError::kNonFinite, [](auto* m) { m->end_m[2] = kNaN; }},
          {"depth_m", DecodeError::kOutOfRange, [](auto* m) { m->depth_m = -1.0f; }},
          {"kind", DecodeError::kOutOfRange, [](auto* m) { m->kind = 3; }}};
}
void AddMutations(Mutations<lcmt_crane_geometry>* out) {
  *out = {{"heading_rad", DecodeError::kNonFinite, [](auto* m) { m->heading_rad = kNaN; }},
          {"boom_length_m", DecodeError::kNonFinite, [](auto* m) { m->boom_length_m = kInf; }},
          {"hook_block_size_m[1]", DecodeError::kNonFinite,
           [](auto* m) { m->hook_block_size_m[1] = -kInf; }}};
}
void AddMutations(Mutations<lcmt_crane_state>* out) {
  *out = {{"slew_rad", DecodeError::kNonFinite, [](auto* m) { m->slew_rad = kNaN; }},
          {"rope_rate_m_s", DecodeError::kNonFinite, [](auto* m) { m->rope_rate_m_s = kInf; }},
          {"hook_world_m[2]", DecodeError::kNonFinite, [](auto* m) { m->hook_world_m[2] = kNaN; }},
          {"crane_index", DecodeError::kOutOfRange, [](auto* m) { m->crane_index = -1; }},
          {"lmi_state", DecodeError::kOutOfRange, [](auto* m) { m->lmi_state = 5; }}};
}
void AddMutations(Mutations<lcmt_alarm>* out) {
  *out = {{"position_m[0]", DecodeError::kNonFinite, [](auto* m) { m->position_m[0] = kNaN; }},
          {"code", DecodeError::kOutOfRange, [](auto* m) { m->code = 42; }},
          {"severity", DecodeError::kOutOfRange, [](auto* m) { m->severity = -3; }}};
}
void AddMutations(Mutations<lcmt_clearance>* out) {
  *out = {{"distance_m", DecodeError::kNonFinite, [](auto* m) { m->distance_m = kNaN; }},
          {"distance_m", DecodeError::kOutOfRange, [](auto* m) { m->distance_m = -2.0; }},
          {"point_nearest_m[2]", DecodeError::kNonFinite, [](auto* m) { m->point_nearest_m[2] = kInf; }},
          {"level", DecodeError::kOutOfRange, [](auto* m) { m->level = 3; }}};
}
void AddMutations(Mutations<lcmt_heartbeat>* out) {
  *out = {{"rate_hz", DecodeError::kNonFinite, [](auto* m) { m->rate_hz = kNaN; }},
          {"crane_index", DecodeError::kOutOfRange, [](auto* m) { m->crane_index = 7; }},
          {"rejected_packets", DecodeError::kOutOfRange, [](auto* m) { m->rejected_packets = -1; }},
          {"process", DecodeError::kOutOfRange, [](auto* m) { m->process.clear(); }}};
}
void AddMutations(Mutations<lcmt_operator_command>* out) {
  *out = {{"hoist_up", DecodeError::kOutOfRange, [](auto* m) { m->hoist_up = 5.0f; }},
          {"slew_left", DecodeError::kOutOfRange, [](auto* m) { m->slew_left = -1.5f; }},
          {"boom_up", DecodeError::kNonFinite, [](auto* m) { m->boom_up = kNaN; }},
          {"travel_forward", DecodeError::kNonFinite, [](auto* m) { m->travel_forward = -kInf; }},
          {"crane_index", DecodeError::kOutOfRange, [](auto* m) { m->crane_index = 2; }},
          {"dead_man", DecodeError::kOutOfRange, [](auto* m) { m->dead_man = 2; }},
          {"rigging_tie", DecodeError::kOutOfRange, [](auto* m) { m->rigging_tie = -1; }},
          {"station_id", DecodeError::kOutOfRange, [](auto* m) { m->station_id.clear(); }}};
}
void AddMutations(Mutations<lcmt_envelope>* out) {
  *out = {{"counter", DecodeError::kOutOfRange, [](auto* m) { m->counter = 0; }},
          {"sender", DecodeError::kOutOfRange, [](auto* m) { m->sender = "station\x1b[2J"; }},
          {"session_id", DecodeError::kOutOfRange, [](auto* m) { m->session_id.clear(); }}};
}
void AddMutations(Mutations<lcmt_instructor_command>* out) {
  *out = {{"action", DecodeError::kOutOfRange, [](auto* m) { m->action = 0; }},
          {"crane_index", DecodeError::kOutOfRange, [](auto* m) { m->crane_index = 2; }},
          {"values[2]", DecodeError::kNonFinite, [](auto* m) { m->values[2] = kNaN; }},
          {"station_id", DecodeError::kOutOfRange, [](auto* m) { m->station_id = "instructor\n"; }}};
}
void AddMutations(Mutations<lcmt_input>* out) {
  *out = {{"kind", DecodeError::kOutOfRange, [](auto* m) { m->kind = 10; }},
          {"step", DecodeError::kOutOfRange, [](auto* m) { m->step = -1; }},
          {"sticks[3]", DecodeError::kOutOfRange, [](auto* m) { m->sticks[3] = 4.0f; }},
          {"fault_values", DecodeError::kNonFinite, [](auto* m) { m->fault_values[1] = kNaN; }},
          {"origin", DecodeError::kOutOfRange, [](auto* m) { m->origin = "station\x1b[2J"; }}};
}
void AddMutations(Mutations<lcmt_session_notice>* out) {
  *out = {{"kind", DecodeError::kOutOfRange, [](auto* m) { m->kind = 0; }},
          {"action", DecodeError::kOutOfRange, [](auto* m) { m->action = 3; }}};
}
void AddMutations(Mutations<lcmt_world_state>* out) {
  *out = {{"real_time_factor", DecodeError::kNonFinite,
           [](auto* m) { m->real_time_factor = kNaN; }},
          {"run_state", DecodeError::kOutOfRange, [](auto* m) { m->run_state = 9; }},
          {"cranes[1].luff_rad", DecodeError::kNonFinite, [](auto* m) { m->cranes[1].luff_rad = kNaN; }},
          {"cranes[0].crane_index", DecodeError::kOutOfRange,
           [](auto* m) { m->cranes[0].crane_index = 3; }},
          {"bodies[1].position_m[2]", DecodeError::kNonFinite,
           [](auto* m) { m->bodies[1].position_m[2] = kNaN; }},
          {"bodies[2].quaternion_wxyz[0]", DecodeError::kNonFinite,
           [](auto* m) { m->bodies[2].quaternion_wxyz[0] = kInf; }},
          {"load_cog_world_m[1]", DecodeError::kNonFinite,
           [](auto* m) { m->load_cog_world_m[1] = -kInf; }},
          {"load_speed_m_s", DecodeError::kNonFinite, [](auto* m) { m->load_speed_m_s = kNaN; }},
          {"load_clearance_m", DecodeError::kNonFinite,
           [](auto* m) { m->load_clearance_m = kInf; }},
          {"load_supported_fraction", DecodeError::kOutOfRange,
           [](auto* m) { m->load_supported_fraction = 1.5; }},
          {"alarms[1].code", DecodeError::kOutOfRange, [](auto* m) { m->alarms[1].code = 0; }},
          {"clearances[2].distance_m", DecodeError::kNonFinite,
           [](auto* m) { m->clearances[2].distance_m = kNaN; }}};
}
void AddMutations(Mutations<lcmt_scene_description>* out) {
  *out = {{"chunk_index", DecodeError::kOutOfRange, [](auto* m) { m->chunk_index = 5; }},
          {"chunk_count", DecodeError::kOutOfRange, [](auto* m) { m->chunk_count = 0; }},
          {"cranes[1].boom_length_m", DecodeError::kNonFinite,
           [](auto* m) { m->cranes[1].boom_length_m = kNaN; }},
          {"saddle_size_m[1][2]", DecodeError::kNonFinite,
           [](auto* m) { m->saddle_size_m[1][2] = kInf; }},
          {"elements[3].start_m[0]", DecodeError::kNonFinite,
           [](auto* m) { m->elements[3].start_m[0] = kNaN; }},
          {"elements[0].kind", DecodeError::kOutOfRange, [](auto* m) { m->elements[0].kind = -1; }}};
}

// Writes `value`, clamped to what `width` bytes hold, big-endian at `offset`.
void WriteSigned(std::vector<uint8_t>* bytes, int64_t offset, int width, int64_t value) {
  if (width < 8) {
    const int64_t high = (int64_t{1} << (8 * width - 1)) - 1;
    const int64_t low = -high - 1;
    value = value < low ? low : (value > high ? high : value);
  }
  const auto raw = static_cast<uint64_t>(value);
  for (int i = 0; i < width; ++i) {
    (*bytes)[static_cast<size_t>(offset + i)] =
        static_cast<uint8_t>(raw >> (8 * (width - 1 - i)));
  }
}

void WriteFingerprint(std::vector<uint8_t>* bytes, int64_t fingerprint) {
  WriteSigned(bytes, 0, 8, fingerprint);
}

// Up to `cap` indices spread evenly over [0, n), in order, first and last included.
std::vector<int64_t> Spread(int64_t n, int cap) {
  std::vector<int64_t> picks;
  if (n <= 0 || cap <= 0) return picks;
  if (n <= cap) {
    for (int64_t i = 0; i < n; ++i) picks.push_back(i);
    return picks;
  }
  for (int i = 0; i < cap; ++i) picks.push_back(cap == 1 ? 0 : i * (n - 1) / (cap - 1));
  return picks;
}

std::vector<int64_t> AllFingerprints() {
  return {lcmt_alarm::getHash(),         lcmt_body_pose::getHash(),  lcmt_clearance::getHash(),
          lcmt_crane_geometry::getHash(), lcmt_crane_state::getHash(),
          lcmt_heartbeat::getHash(),     lcmt_operator_command::getHash(),
          lcmt_scene_description::getHash(), lcmt_steel_element::getHash(),
          lcmt_world_state::getHash(),   lcmt_envelope::getHash(),
          lcmt_instructor_command::getHash(), lcmt_session_notice::getHash(), lcmt_input::getHash()};
}

}  // namespace

template <class T>
std::vector<HostilePacket> MakeHostilePackets(const HostileOptions& options) {
  const std::string type_name = T::getTypeName();
  const int cap = options.count_per_kind;
  const T sample = SampleMessage<T>(options.seed);
  const std::vector<uint8_t> valid = Encode(sample);
  const auto size = static_cast<int64_t>(valid.size());
  std::mt19937 random(options.seed * 2654435761u + 17u);
  auto random_bytes = [&random](size_t count) {
    std::vector<uint8_t> bytes(count);
    for (uint8_t& byte : bytes) byte = static_cast<uint8_t>(random());
    return bytes;
  };
  std::vector<HostilePacket> out;
  auto add = [&out](HostileKind kind, std::vector<uint8_t> bytes, DecodeError expected,
                    bool exact, std::string field) {
    out.push_back({kind, std::move(bytes), expected, exact, std::move(field)});
  };

  // Length fields, located by the walker itself on the valid sample.
  std::vector<LengthField> fields;
  MessageLimits<T>::PrecheckLengths(valid.data(), size, nullptr, &fields);
  for (int64_t pick : Spread(static_cast<int64_t>(fields.size()), cap)) {
    const LengthField& f = fields[static_cast<size_t>(pick)];
    const int64_t type_min = -(int64_t{1} << (8 * f.width - 1));
    const int64_t type_max = -type_min - 1;
    const int64_t remaining = size - (f.offset + f.width);
    auto with = [&](int64_t value) {
      std::vector<uint8_t> bytes = valid;
      WriteSigned(&bytes, f.offset, f.width, value);
      return bytes;
    };
    const DecodeError bad = DecodeError::kBadArrayLength;
    add(HostileKind::kNegativeLength, with(-1), bad, true, f.path);
    add(HostileKind::kNegativeLength, with(type_min), bad, true, f.path);
    add(HostileKind::kHugeLength, with(type_max), bad, true, f.path);
    // Past the remaining bytes (each element is at least one byte); clamped to the width, which
    // is then above the field's bound: rejected either way.
    add(HostileKind::kOverflowLength, with(remaining + 1), bad, true, f.path);
    if (f.is_string) {
      add(HostileKind::kZeroStringLength, with(0), bad, true, f.path);
      std::vector<uint8_t> no_nul = valid;
      no_nul[static_cast<size_t>(f.offset + f.width + f.value - 1)] = 'X';
      add(HostileKind::kMissingNul, std::move(no_nul), DecodeError::kDecodeFailed, true, f.path);
      if (f.value >= 2) {
        std::vector<uint8_t> inner_nul = valid;
        inner_nul[static_cast<size_t>(f.offset + f.width)] = 0;
        add(HostileKind::kEmbeddedNul, std::move(inner_nul), DecodeError::kDecodeFailed, true,
            f.path);
      }
    }
  }

  // Prefixes of the valid packet; shorter than the fingerprint is kTooSmall, anything longer
  // ends inside a field (kDecodeFailed) or leaves a count unable to fit (kBadArrayLength).
  for (int64_t length : Spread(size, cap)) {
    std::vector<uint8_t> prefix(valid.begin(), valid.begin() + length);
    if (length < 8) {
      add(HostileKind::kTruncated, std::move(prefix), DecodeError::kTooSmall, true, type_name);
    } else {
      add(HostileKind::kTruncated, std::move(prefix), DecodeError::kDecodeFailed, false,
          type_name);
    }
  }

  for (int extra : {1, 3, 16}) {
    std::vector<uint8_t> longer = valid;
    for (int i = 0; i < extra; ++i) longer.push_back(static_cast<uint8_t>(random()));
    add(HostileKind::kTrailingBytes, std::move(longer), DecodeError::kBadArrayLength, true,
        "trailing");
  }

  for (int64_t fingerprint : AllFingerprints()) {
    if (fingerprint == T::getHash()) fingerprint ^= 1;  // one flipped bit: no type at all
    std::vector<uint8_t> bytes = valid;
    WriteFingerprint(&bytes, fingerprint);
    add(HostileKind::kWrongFingerprint, std::move(bytes), DecodeError::kBadFingerprint, true,
        "fingerprint");
  }

  const std::vector<int64_t> known = AllFingerprints();
  auto is_known = [&known](const std::vector<uint8_t>& bytes) {
    if (bytes.size() < 8) return false;
    int64_t fingerprint = 0;
    for (int i = 0; i < 8; ++i) fingerprint = (fingerprint << 8) | bytes[static_cast<size_t>(i)];
    for (int64_t k : known) {
      if (k == fingerprint) return true;
    }
    return false;
  };
  for (int i = 0; i < cap; ++i) {
    std::vector<uint8_t> bytes = random_bytes(random() % 513);
    if (is_known(bytes)) bytes[0] ^= 0x80;  // never happens in practice; keeps the promise
    if (static_cast<int64_t>(bytes.size()) > MessageLimits<T>::MaxEncodedSize()) {
      add(HostileKind::kRandomBytes, std::move(bytes), DecodeError::kTooLarge, true, "limit");
    } else if (bytes.size() < 8) {
      add(HostileKind::kRandomBytes, std::move(bytes), DecodeError::kTooSmall, true, type_name);
    } else {
      add(HostileKind::kRandomBytes, std::move(bytes), DecodeError::kBadFingerprint, true,
          "fingerprint");
    }
  }
  for (int i = 0; i < cap; ++i) {
    // The right fingerprint and random content. A random body that happens to be a valid
    // message (possible in principle for the small fixed-size types) is redrawn, at most 8 times.
    for (int attempt = 0; attempt < 8; ++attempt) {
      std::vector<uint8_t> bytes = random_bytes(8 + random() % 513);
      WriteFingerprint(&bytes, T::getHash());
      T scratch;
      if (SafeDecode<T>(bytes.data(), static_cast<int64_t>(bytes.size()), &scratch, nullptr) ==
          DecodeError::kOk) {
        continue;
      }
      add(HostileKind::kRandomBody, std::move(bytes), DecodeError::kDecodeFailed, false,
          type_name);
      break;
    }
  }

  const int64_t max_size = MessageLimits<T>::MaxEncodedSize();
  constexpr size_t kGarbageBytes = 60 * 1024;
  {
    std::vector<uint8_t> plain = random_bytes(kGarbageBytes);
    if (is_known(plain)) plain[0] ^= 0x80;
    std::vector<uint8_t> behind = random_bytes(kGarbageBytes);
    WriteFingerprint(&behind, T::getHash());
    if (static_cast<int64_t>(kGarbageBytes) > max_size) {
      add(HostileKind::kGarbage60k, std::move(plain), DecodeError::kTooLarge, true, "limit");
      add(HostileKind::kGarbage60k, std::move(behind), DecodeError::kTooLarge, true, "limit");
    } else {
      add(HostileKind::kGarbage60k, std::move(plain), DecodeError::kBadFingerprint, true,
          "fingerprint");
      add(HostileKind::kGarbage60k, std::move(behind), DecodeError::kDecodeFailed, false,
          type_name);
    }
  }
  {
    std::vector<uint8_t> oversize(static_cast<size_t>(max_size + 1), 0);
    WriteFingerprint(&oversize, T::getHash());
    add(HostileKind::kOversize, std::move(oversize), DecodeError::kTooLarge, true, "limit");
  }

  Mutations<T> mutations;
  AddMutations(&mutations);
  for (const Mutation<T>& mutation : mutations) {
    T broken = sample;
    mutation.apply(&broken);
    const HostileKind kind = mutation.expected == DecodeError::kNonFinite
                                 ? HostileKind::kNonFinite
                                 : HostileKind::kOutOfRange;
    add(kind, Encode(broken), mutation.expected, true, mutation.field);
  }
  return out;
}

#define RIG_TRANSPORT_INSTANTIATE(Type) \
  template std::vector<HostilePacket> MakeHostilePackets<Type>(const HostileOptions&);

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
