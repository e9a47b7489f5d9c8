// Signed envelopes (crane_msgs::lcmt_envelope): every rig message is signed by its sender and
// opened, checked and verified by its receivers before any handler sees it.
//
// Signer: one per publishing process, holding its roster key. Seal() encodes the inner message
// into an envelope with the session id, the sender's id and the next counter, and signs
//   "crane-rig envelope v1" NUL channel NUL session_id NUL sender NUL counter(8 bytes BE) payload
// with libsodium's crypto_sign_detached (Ed25519). The counter starts at the wall clock in
// microseconds, so that a restarted process continues above what its predecessor sent.
//
// Verifier: one per receiving process, holding the roster. Open() checks, cheapest first:
//   1. the packet decodes as an envelope (else kUnsigned: a plain or foreign packet),
//   2. session id equal to the roster's (kWrongSession),
//   3. sender in the roster (kUnknownSender) and allowed on this channel (kNotAllowed),
//   4. counter newer than the last one accepted from that sender on that channel (kReplayed),
//   5. the sender's verification budget (kRateLimited: a flood cannot make a process spend its
//      CPU on signatures; budget_per_s per sender, burst twice that),
//   6. the signature (kBadSignature),
// and only then records the counter and hands out the payload (the inner message's bytes) and
// the sender's roster entry. The inner message is decoded by SafeDecode as before.
// Counters are kept per sender and channel: one sender's channels are signed from one counter,
// but a lost or late packet on one channel must not reject the next one on another.
//
// Thread rules: a Signer or Verifier is used by one thread at a time (the caller's lock);
// Seal and Open allocate only while their buffers grow.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "crane_msgs/lcmt_envelope.hpp"
#include "transport/keys.h"
#include "transport/roster.h"
#include "transport/safe_decode.h"

namespace rig::transport {

inline constexpr int64_t kMaxPayloadBytes = kMaxEnvelopePayloadBytes;

class Signer {
 public:
  // `key.id` must be a member of `roster` with the same public key (std::invalid_argument
  // otherwise, naming the id). first_counter: 0 = the wall clock in microseconds.
  Signer(const Roster& roster, MemberKey key, int64_t first_counter = 0);

  // Encodes `message` and seals it for `channel`; the envelope's bytes are valid until the next
  // call. Returns false (and nothing) if the message does not encode within kMaxPayloadBytes.
  template <class T>
  bool Seal(const std::string& channel, const T& message, int64_t utime_us, const std::vector<uint8_t>** out);
  // The same for an already encoded payload.
  bool SealBytes(const std::string& channel, const uint8_t* payload, int64_t size, int64_t utime_us,
                 const std::vector<uint8_t>** out);

  const std::string& sender() const { return key_.id; }
  const std::string& session_id() const { return session_id_; }
  int64_t counter() const { return counter_; }

 private:
  MemberKey key_;
  std::string session_id_;
  int64_t counter_;
  std::vector<uint8_t> payload_, signed_bytes_, envelope_bytes_;
  crane_msgs::lcmt_envelope envelope_;
};

struct VerifierSettings {
  double budget_per_s = 1000.0;  // signature checks per sender per second (60 Hz states, 50 Hz
                                 // commands and their bursts fit many times over)
};

class Verifier {
 public:
  Verifier(Roster roster, VerifierSettings settings = VerifierSettings());

  // Opens `data` received on `channel` at now_us (any monotonic clock). kOk with *payload and
  // *size pointing into the verifier's buffer (valid until the next call) and *sender at the
  // roster entry; else the reason, with a one-line *detail (may be null).
  DecodeError Open(const std::string& channel, const void* data, int64_t size, int64_t now_us,
                   const uint8_t** payload, int64_t* payload_size, const RosterMember** sender,
                   std::string* detail);

  const Roster& roster() const { return roster_; }

 private:
  struct SenderState {
    double tokens = 0.0;
    int64_t refilled_us = 0;
    std::map<std::string, int64_t> last_counter;  // per channel
  };

  Roster roster_;
  VerifierSettings settings_;
  std::map<std::string, SenderState> senders_;
  crane_msgs::lcmt_envelope envelope_;
  std::vector<uint8_t> signed_bytes_;
};

// The bytes that are signed (above), into *out (reused).
void SignedBytes(const std::string& channel, const std::string& session_id, const std::string& sender,
                 int64_t counter, const uint8_t* payload, int64_t size, std::vector<uint8_t>* out);

template <class T>
bool Signer::Seal(const std::string& channel, const T& message, int64_t utime_us,
                  const std::vector<uint8_t>** out) {
  const int64_t size = message.getEncodedSize();
  if (size > kMaxPayloadBytes) return false;
  payload_.resize(static_cast<size_t>(size));
  if (message.encode(payload_.data(), 0, static_cast<int>(size)) != size) return false;
  return SealBytes(channel, payload_.data(), size, utime_us, out);
}

}  // namespace rig::transport
