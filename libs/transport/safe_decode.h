// Decoding LCM packets without trusting the wire.
//
// LCM 1.3.1's generated decoders abort the process on a packet with the right fingerprint and a
// bad array length, and allocate whatever a length field claims. Every process therefore
// subscribes untyped and decodes through SafeDecode, which checks the packet against a
// per-type bound before decoding, decodes inside try/catch, and validates the decoded values.
//
// What the generated `_decodeNoHash` does with a hostile packet (observed on LCM 1.3.1, g++ 12):
//   * a negative array count (`num_bodies = -1`) is passed to std::vector::resize, which throws
//     std::length_error; thrown inside a typed LCM handler it unwinds out of lcm_handle(), and
//     either nobody catches it (std::terminate) or the caller does and the next handle() aborts
//     on LCM's `assert(!lcm->in_handle)`: the process dies either way;
//   * a huge count (`num_elements = 100000000` in a 56-byte packet) value-initialises the vector
//     before any byte is read: 3.9 GB resident, or std::bad_alloc -> abort under a memory limit;
//   * a string length of 0 or below is passed as `length - 1` to std::string::assign (throws);
//   * a string with a NUL before its end decodes, but re-encodes shorter (the encoder uses
//     strlen): SafeDecode rejects it so that what was decoded is what was sent.
// SafeDecode walks every length field first (no allocation), so none of that can happen.
//
// Thread rules: every function here is reentrant and keeps no state.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rig::transport {

// Why a packet was rejected; kOk when accepted.
enum class DecodeError : int {
  kOk = 0,
  kTooLarge,         // bigger than the type's MaxEncodedSize
  kTooSmall,         // shorter than the fingerprint
  kBadFingerprint,   // another type's packet on this channel
  kBadArrayLength,   // a length field out of the type's bounds, or inconsistent with the size
  kDecodeFailed,     // the generated decoder reported an error or threw
  kNonFinite,        // a NaN or infinite number where a finite one is required
  kOutOfRange,       // a value outside the field's documented range
  // Trust (envelope.h): the packet decodes, but nobody entitled to it signed it.
  kUnsigned,         // not a signed envelope (a plain message, or garbage)
  kWrongSession,     // signed for another session
  kUnknownSender,    // the sender is not in the roster
  kNotAllowed,       // the sender's role may not publish on this channel, or for this crane
  kReplayed,         // the counter is not newer than the last one accepted from that sender
  kRateLimited,      // the sender is over its signature-check budget
  kBadSignature,     // the signature does not verify with the sender's roster key
};

// Number of DecodeError values, for per-reason counters.
inline constexpr int kDecodeErrorCount = 15;

const char* DecodeErrorName(DecodeError error);

// Bounds on what one packet may carry. Chosen from the message comments in lcmtypes/ with room
// to spare; a packet that exceeds one is rejected with kBadArrayLength before anything is
// allocated. Each periodic type's worst case stays under its MaxEncodedSize (tested).
inline constexpr int kMaxCranes = 2;                   // lcmt_world_state, lcmt_scene_description
inline constexpr int kMaxBodies = 256;                 // lcmt_world_state.bodies (about 30 used)
inline constexpr int kMaxAlarms = 32;                  // lcmt_world_state.alarms (up to 16 used)
inline constexpr int kMaxClearances = 16;              // lcmt_world_state.clearances (7 used)
inline constexpr int kMaxSaddles = 8;                  // lcmt_scene_description saddles
inline constexpr int kMaxElementsPerChunk = 1500;      // lcmt_scene_description.elements
inline constexpr int kMaxNameChars = 64;               // names and ids, NUL not counted
inline constexpr int kMaxStationListChars = 256;       // ids joined by ", " (e-stop pressers)
inline constexpr int kMaxTextChars = 256;              // lcmt_alarm.text, NUL not counted
inline constexpr int kMaxEnvelopePayloadBytes = 131072; // lcmt_envelope.payload
inline constexpr double kAxisSlack = 0.01;             // |operator axis| <= 1 + kAxisSlack
inline constexpr double kQuaternionNormSlack = 0.01;   // |norm(q) - 1| <= this

// One length field met while walking a packet: an array count or a string length. Reported to
// tests and to the hostile sender so that they can corrupt exactly that field.
struct LengthField {
  int64_t offset = 0;      // bytes from the start of the packet (fingerprint included)
  int width = 0;           // 1, 2 or 4 bytes, big-endian two's complement
  bool is_string = false;  // string length (counts the NUL) rather than an array count
  int64_t value = 0;       // the value found on the wire
  std::string path;        // "num_bodies", "cranes[1].name", "alarms[0].text"
};

// Per-type limits and validation; defined in safe_decode.cc for every crane_msgs type:
// lcmt_alarm, lcmt_body_pose, lcmt_clearance, lcmt_crane_geometry, lcmt_crane_state, lcmt_envelope,
// lcmt_heartbeat, lcmt_instructor_command, lcmt_operator_command, lcmt_scene_description,
// lcmt_session_notice, lcmt_steel_element, lcmt_world_state.
template <typename T>
struct MessageLimits {
  // Bytes, fingerprint included: 64 KiB for a scene chunk, well under that for periodic types.
  static int64_t MaxEncodedSize();
  // Walks the whole packet (fingerprint included, its value not checked) following the wire
  // format, without allocating: every count must be >= 0, within its bound and fit in the bytes
  // that remain; every string length must be >= 1, within its bound, fit, and end in its only
  // NUL; no byte may be left over. kOk if so; otherwise kBadArrayLength (a length field or the size is
  // inconsistent) or kDecodeFailed (the packet ends inside a fixed field, a string lacks its
  // final NUL or has one inside), with *detail (may be null) naming the field. If `fields` is not null the length
  // fields met are appended to it (this allocates; for tests and tools only).
  static DecodeError PrecheckLengths(const uint8_t* data, int64_t size, std::string* detail,
                                     std::vector<LengthField>* fields = nullptr);
  // Checks finiteness, ranges, num_* == vector sizes and string bounds of a decoded (or locally
  // built) message; kOk, or kNonFinite / kOutOfRange / kBadArrayLength with *detail (may be
  // null) naming the field, e.g. "lcmt_world_state: bodies[3].position_m[1] is nan".
  static DecodeError Validate(const T& message, std::string* detail);
};

// Decodes `size` bytes into *out. On failure returns the reason, leaves *out unspecified and
// writes a one-line description to *detail (may be null). Never throws, never aborts, never
// allocates more than MaxEncodedSize-proportional memory.
template <typename T>
DecodeError SafeDecode(const void* data, int64_t size, T* out, std::string* detail);

// The type name of a crane_msgs fingerprint ("lcmt_heartbeat"), or nullptr if it is none of
// them. Used to say what a wrong-channel packet actually was.
const char* TypeNameOfFingerprint(int64_t fingerprint);

}  // namespace rig::transport
