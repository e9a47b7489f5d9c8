#include "transport/wire_walk.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace rig::transport::internal {

void FieldPath::Push(const char* array, int64_t index) {
  // Deeper than kMaxDepth is a programming error in safe_decode.cc, not a wire error.
  if (depth_ >= kMaxDepth) {
    std::fprintf(stderr, "rig_transport: FieldPath deeper than %d\n", kMaxDepth);
    std::abort();
  }
  frames_[depth_++] = Frame{array, index};
}

void FieldPath::Pop() {
  if (depth_ > 0) --depth_;
}

std::string FieldPath::Format(const char* leaf, int64_t leaf_index) const {
  std::string out;
  for (int i = 0; i < depth_; ++i) {
    if (i > 0) out += '.';
    out += frames_[i].name;
    out += '[' + std::to_string(frames_[i].index) + ']';
  }
  if (leaf[0] != '\0') {
    if (!out.empty()) out += '.';
    out += leaf;
  }
  if (leaf_index >= 0) out += '[' + std::to_string(leaf_index) + ']';
  return out;
}

WireWalk::WireWalk(const char* type_name, const uint8_t* data, int64_t size, std::string* detail,
                   std::vector<LengthField>* fields)
    : type_name_(type_name), data_(data), size_(size), detail_(detail), fields_(fields) {}

bool WireWalk::Fail(DecodeError error, const std::string& what) {
  if (error_ != DecodeError::kOk) return false;
  error_ = error;
  if (detail_ != nullptr) *detail_ = std::string(type_name_) + ": " + what;
  return false;
}

int64_t WireWalk::ReadSigned(int width) const {
  uint64_t raw = 0;
  for (int i = 0; i < width; ++i) raw = (raw << 8) | data_[pos_ + i];
  // Sign-extend from `width` bytes.
  const int shift = 64 - 8 * width;
  return static_cast<int64_t>(raw << shift) >> shift;
}

bool WireWalk::Fixed(const char* field, int64_t bytes) {
  if (error_ != DecodeError::kOk) return false;
  if (size_ - pos_ < bytes) {
    return Fail(DecodeError::kDecodeFailed,
                "truncated: packet ends inside " + path_.Format(field) + " (needs " +
                    std::to_string(bytes) + " bytes at offset " + std::to_string(pos_) + ", " +
                    std::to_string(size_ - pos_) + " remain)");
  }
  pos_ += bytes;
  return true;
}

bool WireWalk::Count(const char* field, int width, int64_t max_count, int64_t min_element_bytes,
                     int64_t* count) {
  *count = 0;
  const int64_t offset = pos_;
  if (!Fixed(field, width)) return false;
  pos_ = offset;
  const int64_t value = ReadSigned(width);
  pos_ += width;
  if (fields_ != nullptr) fields_->push_back({offset, width, false, value, path_.Format(field)});
  const int64_t remaining = size_ - pos_;
  if (value < 0) {
    return Fail(DecodeError::kBadArrayLength,
                path_.Format(field) + " = " + std::to_string(value) + " is negative");
  }
  if (value > max_count) {
    return Fail(DecodeError::kBadArrayLength, path_.Format(field) + " = " +
                                                  std::to_string(value) + " exceeds the limit " +
                                                  std::to_string(max_count));
  }
  // value <= 2^31 and min_element_bytes <= 64 KiB: the product fits in int64_t.
  if (value * min_element_bytes > remaining) {
    return Fail(DecodeError::kBadArrayLength,
                path_.Format(field) + " = " + std::to_string(value) + " needs at least " +
                    std::to_string(value * min_element_bytes) + " bytes, " +
                    std::to_string(remaining) + " remain");
  }
  *count = value;
  return true;
}

bool WireWalk::String(const char* field, int64_t max_chars) {
  const int64_t offset = pos_;
  if (!Fixed(field, 4)) return false;
  pos_ = offset;
  const int64_t length = ReadSigned(4);
  pos_ += 4;
  if (fields_ != nullptr) fields_->push_back({offset, 4, true, length, path_.Format(field)});
  const int64_t remaining = size_ - pos_;
  if (length < 1) {
    return Fail(DecodeError::kBadArrayLength, "string " + path_.Format(field) + " length " +
                                                  std::to_string(length) +
                                                  " is below 1 (it counts the NUL)");
  }
  if (length - 1 > max_chars) {
    return Fail(DecodeError::kBadArrayLength, "string " + path_.Format(field) + " length " +
                                                  std::to_string(length) + " exceeds the limit " +
                                                  std::to_string(max_chars + 1));
  }
  if (length > remaining) {
    return Fail(DecodeError::kBadArrayLength, "string " + path_.Format(field) + " length " +
                                                  std::to_string(length) + " exceeds the " +
                                                  std::to_string(remaining) + " bytes that remain");
  }
  if (data_[pos_ + length - 1] != 0) {
    return Fail(DecodeError::kDecodeFailed,
                "string " + path_.Format(field) + " is not NUL-terminated");
  }
  // A NUL inside would decode (std::string keeps it) but re-encode shorter (strlen).
  if (std::memchr(data_ + pos_, 0, static_cast<size_t>(length - 1)) != nullptr) {
    return Fail(DecodeError::kDecodeFailed,
                "string " + path_.Format(field) + " has a NUL before its end");
  }
  pos_ += length;
  return true;
}

bool WireWalk::Finish() {
  if (error_ != DecodeError::kOk) return false;
  if (pos_ != size_) {
    return Fail(DecodeError::kBadArrayLength, std::to_string(size_ - pos_) +
                                                  " trailing bytes after the last field (packet " +
                                                  std::to_string(size_) + " bytes)");
  }
  return true;
}

bool FieldCheck::Fail(DecodeError error, const std::string& what) {
  if (error_ != DecodeError::kOk) return false;
  error_ = error;
  if (detail_ != nullptr) *detail_ = std::string(type_name_) + ": " + what;
  return false;
}

namespace {
std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}
}  // namespace

bool FieldCheck::Finite(const char* field, double value) {
  if (error_ != DecodeError::kOk) return false;
  if (!std::isfinite(value)) {
    return Fail(DecodeError::kNonFinite, path_.Format(field) + " is " + Number(value));
  }
  return true;
}

bool FieldCheck::Finite(const char* field, const double* values, int count) {
  if (error_ != DecodeError::kOk) return false;
  for (int i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) {
      return Fail(DecodeError::kNonFinite, path_.Format(field, i) + " is " + Number(values[i]));
    }
  }
  return true;
}

bool FieldCheck::Finite(const char* field, const float* values, int count) {
  if (error_ != DecodeError::kOk) return false;
  for (int i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) {
      return Fail(DecodeError::kNonFinite, path_.Format(field, i) + " is " + Number(values[i]));
    }
  }
  return true;
}

bool FieldCheck::InRange(const char* field, int64_t value, int64_t low, int64_t high) {
  if (error_ != DecodeError::kOk) return false;
  if (value < low || value > high) {
    return Fail(DecodeError::kOutOfRange, path_.Format(field) + " = " + std::to_string(value) +
                                              " is outside " + std::to_string(low) + ".." +
                                              std::to_string(high));
  }
  return true;
}

bool FieldCheck::Within(const char* field, double value, double low, double high) {
  if (!Finite(field, value)) return false;
  if (value < low || value > high) {
    return Fail(DecodeError::kOutOfRange, path_.Format(field) + " = " + Number(value) +
                                              " is outside " + Number(low) + ".." + Number(high));
  }
  return true;
}

bool FieldCheck::AtLeast(const char* field, double value, double low) {
  if (!Finite(field, value)) return false;
  if (value < low) {
    return Fail(DecodeError::kOutOfRange,
                path_.Format(field) + " = " + Number(value) + " is below " + Number(low));
  }
  return true;
}

bool FieldCheck::NotEmpty(const char* field, const std::string& value) {
  if (error_ != DecodeError::kOk) return false;
  if (value.empty()) return Fail(DecodeError::kOutOfRange, path_.Format(field) + " is empty");
  return true;
}

bool FieldCheck::MaxChars(const char* field, const std::string& value, int64_t max_chars) {
  if (error_ != DecodeError::kOk) return false;
  if (static_cast<int64_t>(value.size()) > max_chars) {
    return Fail(DecodeError::kBadArrayLength, path_.Format(field) + " has " +
                                                  std::to_string(value.size()) +
                                                  " characters, limit " + std::to_string(max_chars));
  }
  // Every string of crane_msgs is a name, an id or a short text shown to people and written to
  // logs: printable ASCII only, so that no control byte or escape sequence reaches a terminal.
  for (size_t i = 0; i < value.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(value[i]);
    if (c < 0x20 || c > 0x7e) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", c);
      return Fail(DecodeError::kOutOfRange,
                  path_.Format(field) + " has the non-printable byte " + hex + " at " + std::to_string(i));
    }
  }
  return true;
}

bool FieldCheck::CountMatches(const char* count_field, int64_t count, const char* vector_field,
                              size_t vector_size, int64_t max_count) {
  if (error_ != DecodeError::kOk) return false;
  if (count < 0 || count > max_count) {
    return Fail(DecodeError::kBadArrayLength, path_.Format(count_field) + " = " +
                                                  std::to_string(count) + " is outside 0.." +
                                                  std::to_string(max_count));
  }
  if (static_cast<size_t>(count) != vector_size) {
    return Fail(DecodeError::kBadArrayLength,
                path_.Format(count_field) + " = " + std::to_string(count) + " but " +
                    path_.Format(vector_field) + " has " + std::to_string(vector_size));
  }
  return true;
}

bool FieldCheck::UnitQuaternion(const char* field, const float* wxyz) {
  if (!Finite(field, wxyz, 4)) return false;
  const double norm = std::sqrt(double(wxyz[0]) * wxyz[0] + double(wxyz[1]) * wxyz[1] +
                                double(wxyz[2]) * wxyz[2] + double(wxyz[3]) * wxyz[3]);
  if (std::fabs(norm - 1.0) > kQuaternionNormSlack) {
    return Fail(DecodeError::kOutOfRange,
                path_.Format(field) + " has norm " + Number(norm) + ", expected 1");
  }
  return true;
}

}  // namespace rig::transport::internal
