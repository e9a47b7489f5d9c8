#include "transport/safe_decode.h"

#include <cinttypes>
#include <cstdio>
#include <exception>

#include "transport/message_rules.h"

namespace rig::transport {

const char* DecodeErrorName(DecodeError error) {
  switch (error) {
    case DecodeError::kOk: return "kOk";
    case DecodeError::kTooLarge: return "kTooLarge";
    case DecodeError::kTooSmall: return "kTooSmall";
    case DecodeError::kBadFingerprint: return "kBadFingerprint";
    case DecodeError::kBadArrayLength: return "kBadArrayLength";
    case DecodeError::kDecodeFailed: return "kDecodeFailed";
    case DecodeError::kNonFinite: return "kNonFinite";
    case DecodeError::kOutOfRange: return "kOutOfRange";
    case DecodeError::kUnsigned: return "kUnsigned";
    case DecodeError::kWrongSession: return "kWrongSession";
    case DecodeError::kUnknownSender: return "kUnknownSender";
    case DecodeError::kNotAllowed: return "kNotAllowed";
    case DecodeError::kReplayed: return "kReplayed";
    case DecodeError::kRateLimited: return "kRateLimited";
    case DecodeError::kBadSignature: return "kBadSignature";
  }
  return "kUnknown";
}

const char* TypeNameOfFingerprint(int64_t fingerprint) {
  using namespace crane_msgs;
  struct Known {
    int64_t hash;
    const char* name;
  };
  // getHash() is a function-local static: initialised once, thread-safe.
  static const Known kKnown[] = {
      {lcmt_alarm::getHash(), lcmt_alarm::getTypeName()},
      {lcmt_body_pose::getHash(), lcmt_body_pose::getTypeName()},
      {lcmt_clearance::getHash(), lcmt_clearance::getTypeName()},
      {lcmt_crane_geometry::getHash(), lcmt_crane_geometry::getTypeName()},
      {lcmt_crane_state::getHash(), lcmt_crane_state::getTypeName()},
      {lcmt_envelope::getHash(), lcmt_envelope::getTypeName()},
      {lcmt_heartbeat::getHash(), lcmt_heartbeat::getTypeName()},
      {lcmt_input::getHash(), lcmt_input::getTypeName()},
      {lcmt_instructor_command::getHash(), lcmt_instructor_command::getTypeName()},
      {lcmt_operator_command::getHash(), lcmt_operator_command::getTypeName()},
      {lcmt_scene_description::getHash(), lcmt_scene_description::getTypeName()},
      {lcmt_session_notice::getHash(), lcmt_session_notice::getTypeName()},
      {lcmt_steel_element::getHash(), lcmt_steel_element::getTypeName()},
      {lcmt_world_state::getHash(), lcmt_world_state::getTypeName()},
  };
  for (const Known& known : kKnown) {
    if (known.hash == fingerprint) return known.name;
  }
  return nullptr;
}

template <typename T>
int64_t MessageLimits<T>::MaxEncodedSize() {
  return internal::MaxEncodedSize(static_cast<const T*>(nullptr));
}

template <typename T>
DecodeError MessageLimits<T>::PrecheckLengths(const uint8_t* data, int64_t size,
                                              std::string* detail,
                                              std::vector<LengthField>* fields) {
  internal::WireWalk walk(T::getTypeName(), data, size, detail, fields);
  if (walk.Fixed("fingerprint", 8) && internal::Walk(static_cast<const T*>(nullptr), &walk)) {
    walk.Finish();
  }
  return walk.error();
}

template <typename T>
DecodeError MessageLimits<T>::Validate(const T& message, std::string* detail) {
  internal::FieldCheck check(T::getTypeName(), detail);
  internal::Check(message, &check);
  return check.error();
}

namespace {

DecodeError Reject(DecodeError error, std::string* detail, const char* type_name,
                   const std::string& what) {
  if (detail != nullptr) *detail = std::string(type_name) + ": " + what;
  return error;
}

std::string Hex(int64_t value) {
  char text[24];
  std::snprintf(text, sizeof(text), "0x%016" PRIx64, static_cast<uint64_t>(value));
  return text;
}

}  // namespace

template <typename T>
DecodeError SafeDecode(const void* data, int64_t size, T* out, std::string* detail) {
  const char* type_name = T::getTypeName();
  const int64_t max_size = MessageLimits<T>::MaxEncodedSize();
  if (data != nullptr && size > max_size) {
    return Reject(DecodeError::kTooLarge, detail, type_name,
                  "packet of " + std::to_string(size) + " bytes exceeds the limit of " +
                      std::to_string(max_size));
  }
  if (data == nullptr || size < 8) {
    return Reject(DecodeError::kTooSmall, detail, type_name,
                  "packet of " + std::to_string(size < 0 ? 0 : size) +
                      " bytes is shorter than the 8-byte fingerprint");
  }
  const auto* bytes = static_cast<const uint8_t*>(data);
  uint64_t raw = 0;
  for (int i = 0; i < 8; ++i) raw = (raw << 8) | bytes[i];
  const auto fingerprint = static_cast<int64_t>(raw);
  if (fingerprint != T::getHash()) {
    const char* actual = TypeNameOfFingerprint(fingerprint);
    return Reject(DecodeError::kBadFingerprint, detail, type_name,
                  "fingerprint " + Hex(fingerprint) + " is " +
                      (actual != nullptr ? std::string("a ") + actual + " packet"
                                         : std::string("no crane_msgs type")) +
                      ", expected " + Hex(T::getHash()));
  }
  const DecodeError precheck = MessageLimits<T>::PrecheckLengths(bytes, size, detail);
  if (precheck != DecodeError::kOk) return precheck;

  // After the walk the generated decoder cannot meet a bad length; the try/catch is for
  // std::bad_alloc and for a walker that has drifted from the .lcm file.
  int consumed = -1;
  try {
    consumed = out->decode(data, 0, static_cast<int>(size));
  } catch (const std::exception& error) {
    return Reject(DecodeError::kDecodeFailed, detail, type_name,
                  std::string("generated decoder threw: ") + error.what());
  } catch (...) {
    return Reject(DecodeError::kDecodeFailed, detail, type_name,
                  "generated decoder threw a non-std exception");
  }
  if (consumed != size) {
    return Reject(DecodeError::kDecodeFailed, detail, type_name,
                  "generated decoder returned " + std::to_string(consumed) + " for a " +
                      std::to_string(size) + "-byte packet");
  }
  return MessageLimits<T>::Validate(*out, detail);
}

#define RIG_TRANSPORT_INSTANTIATE(Type)                                                  \
  template struct MessageLimits<crane_msgs::Type>;                                       \
  template DecodeError SafeDecode<crane_msgs::Type>(const void*, int64_t, crane_msgs::Type*, \
                                                    std::string*);

RIG_TRANSPORT_INSTANTIATE(lcmt_alarm)
RIG_TRANSPORT_INSTANTIATE(lcmt_body_pose)
RIG_TRANSPORT_INSTANTIATE(lcmt_clearance)
RIG_TRANSPORT_INSTANTIATE(lcmt_crane_geometry)
RIG_TRANSPORT_INSTANTIATE(lcmt_crane_state)
RIG_TRANSPORT_INSTANTIATE(lcmt_envelope)
RIG_TRANSPORT_INSTANTIATE(lcmt_heartbeat)
RIG_TRANSPORT_INSTANTIATE(lcmt_input)
RIG_TRANSPORT_INSTANTIATE(lcmt_instructor_command)
RIG_TRANSPORT_INSTANTIATE(lcmt_operator_command)
RIG_TRANSPORT_INSTANTIATE(lcmt_scene_description)
RIG_TRANSPORT_INSTANTIATE(lcmt_session_notice)
RIG_TRANSPORT_INSTANTIATE(lcmt_steel_element)
RIG_TRANSPORT_INSTANTIATE(lcmt_world_state)

#undef RIG_TRANSPORT_INSTANTIATE

}  // namespace rig::transport
