// Malformed packets for every crane_msgs type, built from a valid sample: the corpus that the
// SafeDecode unit tests feed in process and that hostile-sender puts on the wire.
//
// Every packet is guaranteed to be rejected by SafeDecode<T> for the T it was made from, and
// (its fingerprint being T's, a mutated copy of it, or random) by every other type too. Each
// carries the answer SafeDecode must give: `expected` exactly when `exact`, otherwise any
// rejection; and `field`, a text the rejection's detail must contain.
//
// Thread rules: pure functions of their arguments.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "transport/safe_decode.h"

namespace rig::transport::testing {

enum class HostileKind : int {
  kNegativeLength = 0,   // an array count or string length set to -1 or its type's minimum
  kHugeLength,           // a count or string length set to its type's maximum
  kOverflowLength,       // a count or length just past the bytes that remain
  kZeroStringLength,     // a string length of 0 (LCM counts the NUL, so >= 1)
  kMissingNul,           // a string's final NUL overwritten
  kEmbeddedNul,          // a NUL inside a string (decodes, but would re-encode shorter)
  kTruncated,            // a prefix of a valid packet
  kTrailingBytes,        // a valid packet with bytes appended
  kWrongFingerprint,     // a valid body behind another type's (or a corrupted) fingerprint
  kRandomBytes,          // random bytes of random length
  kRandomBody,           // the right fingerprint followed by random bytes
  kGarbage60k,           // 60 KiB of random bytes, plain and behind the right fingerprint
  kOversize,             // one byte past the type's MaxEncodedSize
  kNonFinite,            // a NaN or infinity in a pose, joint, rate or dimension
  kOutOfRange,           // an enum, index, boolean or operator axis out of its range
};
inline constexpr int kHostileKindCount = 15;

const char* HostileKindName(HostileKind kind);

struct HostilePacket {
  HostileKind kind = HostileKind::kRandomBytes;
  std::vector<uint8_t> bytes;
  DecodeError expected = DecodeError::kOk;  // the exact answer when `exact`
  bool exact = false;
  std::string field;  // the rejection detail must contain this (a field path or the type name)
};

struct HostileOptions {
  int count_per_kind = 16;  // cap per kind; random kinds make exactly this many
  uint32_t seed = 1;
};

// The hostile corpus of one type. Defined for the nine crane_msgs types.
template <class T>
std::vector<HostilePacket> MakeHostilePackets(const HostileOptions& options);

}  // namespace rig::transport::testing
