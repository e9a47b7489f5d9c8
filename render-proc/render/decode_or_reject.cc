// The one file that decodes packets. With libs/transport available (RIG_RENDER_HAVE_TRANSPORT,
// set by CMake when the rig_transport target exists) it calls rig::transport::SafeDecode.
// Otherwise it uses the local guard below.
// TODO(render): drop the local guard once rig_transport is always built; SafeDecode then covers
// every type with per-type length prechecks and validation.
#include <exception>

#include "render/decode.h"

#ifdef RIG_RENDER_HAVE_TRANSPORT
#include "transport/safe_decode.h"
#endif

namespace rig::render {
namespace {

#ifdef RIG_RENDER_HAVE_TRANSPORT

template <typename T>
bool Decode(const void* data, int64_t size, T* out, std::string* why) {
  std::string detail;
  const rig::transport::DecodeError error = rig::transport::SafeDecode(data, size, out, &detail);
  if (error == rig::transport::DecodeError::kOk) {
    return true;
  }
  if (why) {
    *why = std::string(rig::transport::DecodeErrorName(error)) + ": " + detail;
  }
  return false;
}

#else

// LCM 1.3.1's generated decoders resize arrays to whatever a length field claims before
// reading the elements, so a 60 KB packet that claims 2e8 steel elements costs gigabytes.
// Small counts (int8, int16) are harmless; the int32 num_elements of a scene chunk is walked
// to and checked against the bytes that follow before decoding.
int64_t ReadBigEndian(const uint8_t* p, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  if (bytes < 8 && (v >> (8 * bytes - 1)) & 1) v |= ~uint64_t{0} << (8 * bytes);  // sign
  return static_cast<int64_t>(v);
}

bool PrecheckScene(const uint8_t* p, int64_t size, std::string* why) {
  auto fail = [&](const char* text) {
    if (why) *why = text;
    return false;
  };
  int64_t pos = 8 + 8 + 8 + 4 + 4 + 4;  // fingerprint, utime, scene_hash, 3 x int32
  if (pos + 1 > size) return fail("truncated header");
  const int64_t num_cranes = ReadBigEndian(p + pos, 1);
  pos += 1;
  if (num_cranes < 0) return fail("negative num_cranes");
  // Bytes of one crane geometry besides its name, from the generated encoder (an empty name
  // encodes as 4 + 1 bytes), so this follows changes of lcmt_crane_geometry.
  static const int64_t kCraneFixed = crane_msgs::lcmt_crane_geometry()._getEncodedSizeNoHash() - 5;
  for (int64_t i = 0; i < num_cranes; ++i) {
    if (pos + 4 > size) return fail("truncated crane name");
    const int64_t name_bytes = ReadBigEndian(p + pos, 4);
    if (name_bytes < 1 || name_bytes > size - pos - 4) return fail("bad crane name length");
    pos += 4 + name_bytes + kCraneFixed;
  }
  pos += 2 * 8 + 3 * 8 + 3 * 8;  // load length and diameter, foundation position and size
  if (pos + 1 > size) return fail("truncated site");
  const int64_t num_saddles = ReadBigEndian(p + pos, 1);
  pos += 1;
  if (num_saddles < 0) return fail("negative num_saddles");
  pos += num_saddles * 2 * 3 * 8;
  if (pos + 4 > size) return fail("truncated before num_elements");
  const int64_t num_elements = ReadBigEndian(p + pos, 4);
  pos += 4;
  static const int64_t kElementBytes = crane_msgs::lcmt_steel_element()._getEncodedSizeNoHash();
  if (num_elements < 0 || num_elements * kElementBytes != size - pos) {
    return fail("num_elements disagrees with the packet size");
  }
  return true;
}

template <typename T>
bool Decode(const void* data, int64_t size, T* out, std::string* why, int64_t max_bytes,
            bool (*precheck)(const uint8_t*, int64_t, std::string*)) {
  if (size > max_bytes) {
    if (why) *why = "packet of " + std::to_string(size) + " bytes exceeds " + std::to_string(max_bytes);
    return false;
  }
  if (size < 8) {
    if (why) *why = "packet shorter than a fingerprint";
    return false;
  }
  if (ReadBigEndian(static_cast<const uint8_t*>(data), 8) != T::getHash()) {
    if (why) *why = std::string("fingerprint is not ") + T::getTypeName();
    return false;
  }
  if (precheck && !precheck(static_cast<const uint8_t*>(data), size, why)) return false;
  try {
    const int used = out->decode(data, 0, static_cast<int>(size));
    if (used < 0) {
      if (why) *why = std::string("decoder rejected the ") + T::getTypeName();
      return false;
    }
    if (used != size) {
      if (why) *why = std::to_string(size - used) + " trailing bytes";
      return false;
    }
  } catch (const std::exception& e) {
    if (why) *why = std::string("decoder threw: ") + e.what();
    return false;
  }
  return true;
}

#endif

}  // namespace

bool DecodeOrReject(const void* data, int64_t size, crane_msgs::lcmt_world_state* out, std::string* why) {
#ifdef RIG_RENDER_HAVE_TRANSPORT
  return Decode(data, size, out, why);
#else
  return Decode(data, size, out, why, kMaxWorldStateBytes, nullptr);
#endif
}

bool DecodeOrReject(const void* data, int64_t size, crane_msgs::lcmt_scene_description* out, std::string* why) {
#ifdef RIG_RENDER_HAVE_TRANSPORT
  return Decode(data, size, out, why);
#else
  return Decode(data, size, out, why, kMaxSceneChunkBytes, &PrecheckScene);
#endif
}

}  // namespace rig::render
