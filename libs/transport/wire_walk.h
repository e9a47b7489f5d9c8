// Internal to rig_transport: the two cursors that safe_decode.cc drives over a packet (WireWalk)
// and over a decoded message (FieldCheck). Neither allocates unless it has an error to describe
// or a caller asked for the list of length fields.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "transport/safe_decode.h"

namespace rig::transport::internal {

// Where in a nested message we are: "cranes[1]" then "name" -> "cranes[1].name". A fixed stack of
// borrowed C strings, so that walking a valid packet builds no strings. Depth 4 covers crane_msgs
// (world_state -> cranes[i] -> field) with room to spare.
class FieldPath {
 public:
  static constexpr int kMaxDepth = 4;
  void Push(const char* array, int64_t index);
  void Pop();
  // "cranes[1].name", "cranes[1].position_m[2]" (leaf_index >= 0), or just the leaf; an empty
  // leaf indexes the innermost array: "saddle_size_m[0][2]".
  std::string Format(const char* leaf, int64_t leaf_index = -1) const;

 private:
  struct Frame {
    const char* name;
    int64_t index;
  };
  Frame frames_[kMaxDepth] = {};
  int depth_ = 0;
};

// Scoped entry into one element of an array (RAII on a FieldPath).
class PathScope {
 public:
  PathScope(FieldPath* path, const char* array, int64_t index) : path_(path) {
    path_->Push(array, index);
  }
  ~PathScope() { path_->Pop(); }
  PathScope(const PathScope&) = delete;
  PathScope& operator=(const PathScope&) = delete;

 private:
  FieldPath* path_;
};

// A bounds-checked cursor over an LCM packet. Every method returns false once anything failed
// (the first failure is latched, with its reason and detail). Integers on the wire are
// big-endian two's complement.
class WireWalk {
 public:
  WireWalk(const char* type_name, const uint8_t* data, int64_t size, std::string* detail,
           std::vector<LengthField>* fields);

  // A fixed-size field of `bytes` bytes. Fails with kDecodeFailed if the packet ends inside it.
  bool Fixed(const char* field, int64_t bytes);
  // An array count of `width` bytes (1, 2, 4). Fails with kBadArrayLength if it is negative,
  // above max_count, or count * min_element_bytes exceeds the bytes that remain.
  bool Count(const char* field, int width, int64_t max_count, int64_t min_element_bytes,
             int64_t* count);
  // An LCM string: int32 length counting the NUL, the bytes, the NUL. kBadArrayLength if the
  // length is < 1, longer than max_chars + 1 or beyond the end; kDecodeFailed if the final byte
  // is not a NUL or another NUL comes before it.
  bool String(const char* field, int64_t max_chars);
  // Succeeds only if every byte was consumed (kBadArrayLength otherwise).
  bool Finish();

  FieldPath* path() { return &path_; }
  DecodeError error() const { return error_; }

 private:
  bool Fail(DecodeError error, const std::string& what);
  int64_t ReadSigned(int width) const;  // at pos_, caller checked the bytes exist

  const char* type_name_;
  const uint8_t* data_;
  int64_t size_;
  int64_t pos_ = 0;
  std::string* detail_;
  std::vector<LengthField>* fields_;
  FieldPath path_;
  DecodeError error_ = DecodeError::kOk;
};

// Validation of decoded values, same latching style as WireWalk.
class FieldCheck {
 public:
  FieldCheck(const char* type_name, std::string* detail) : type_name_(type_name), detail_(detail) {}

  bool Finite(const char* field, double value);
  bool Finite(const char* field, const double* values, int count);
  bool Finite(const char* field, const float* values, int count);
  bool InRange(const char* field, int64_t value, int64_t low, int64_t high);
  bool Within(const char* field, double value, double low, double high);  // also finite
  bool AtLeast(const char* field, double value, double low);               // also finite
  bool Boolean(const char* field, int8_t value) { return InRange(field, value, 0, 1); }
  bool NotEmpty(const char* field, const std::string& value);
  // At most max_chars characters, each printable ASCII (0x20..0x7e; kOutOfRange otherwise).
  bool MaxChars(const char* field, const std::string& value, int64_t max_chars);
  // num_* field against the vector it counts (kBadArrayLength), and against its bound.
  bool CountMatches(const char* count_field, int64_t count, const char* vector_field,
                    size_t vector_size, int64_t max_count);
  bool UnitQuaternion(const char* field, const float* wxyz);

  FieldPath* path() { return &path_; }
  DecodeError error() const { return error_; }

 private:
  bool Fail(DecodeError error, const std::string& what);

  const char* type_name_;
  std::string* detail_;
  FieldPath path_;
  DecodeError error_ = DecodeError::kOk;
};

}  // namespace rig::transport::internal
