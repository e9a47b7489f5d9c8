// Valid crane_msgs messages for tests, fuzz seeds and the hostile sender. Not for production
// code: the values are plausible, not physical.
//
// Thread rules: pure functions of their arguments.
#pragma once

#include <cstdint>
#include <vector>

namespace rig::transport::testing {

// A valid message in which every variable-length array and every string is non-empty (so that
// every length field of the type appears on the wire). Deterministic in `seed`.
// Defined for the twelve crane_msgs types.
template <class T>
T SampleMessage(uint32_t seed);

// The largest message the limits in safe_decode.h allow: every array at its bound, every string
// at its length limit. SafeDecode must accept its encoding.
template <class T>
T LargestMessage();

// LCM encoding of `message`, fingerprint included. Aborts if the generated encoder fails (a
// broken test fixture, not an input error).
template <class T>
std::vector<uint8_t> Encode(const T& message);

}  // namespace rig::transport::testing
