// Signed envelopes (crane_msgs::lcmt_envelope): every rig message is signed by its sender and
// opened, checked and verified by its receivers before any handler sees it.
//
// Signer: one per publishing process, holding its roster key. Seal() encodes the inner message
// into an envelope with the session id, the sender's id, the next counter and the wall time, and
// signs
//   "crane-rig envelope v1" NUL channel NUL session_id NUL sender NUL counter(8 bytes BE)
//   utime(8 bytes BE) payload
// with libsodium's crypto_sign_detached (Ed25519). The counter starts at the wall clock in
// microseconds, so that a restarted process continues above what its predecessor sent.
//
// Verifier: one per receiving process, holding the roster. Open() checks, cheapest first:
//   1. the packet decodes as an envelope (else kUnsigned: a plain or foreign packet),
//   2. session id equal to the roster's (kWrongSession),
//   3. sender in the roster (kUnknownSender) and allowed on this channel (kNotAllowed),
//   4. signed less than max_age_s ago by the receiver's wall clock, and not from the future by
//      more than that (kReplayed: an old recording played back, also to a process that restarted
//      since and remembers no counters; the rig's machines keep their clocks within max_age_s),
//   5. counter newer than the last one accepted from that sender on that channel (kReplayed),
//   6. the verification budget (kRateLimited, below),
//   7. the signature (kBadSignature),
// and only then records the counter and hands out the payload (the inner message's bytes) and
// the sender's roster entry. The inner message is decoded by SafeDecode as before.
// Counters are kept per sender and channel: one sender's channels are signed from one counter,
// but a lost or late packet on one channel must not reject the next one on another.
//
// Budget: a signature check costs about 50 us, and anything on the LAN can claim any sender.
// Good signatures are never limited but by a generous per-sender cap (a runaway member). Bad
// ones are charged to the claimed sender's failure bucket (failure_budget_per_s) and to one
// shared bucket (global_failure_budget_per_s), so forgeries cost bounded CPU and never drain a
// member's own budget. While a sender's failure bucket is empty, only envelopes whose counter
// lies just above its last accepted one (within counter_window: where its genuine next messages
// are) are still checked; the rest are refused unchecked. A blind forger then costs nothing and
// locks nobody out; one that sniffs the counters can still crowd the member out, as any flood of
// a LAN can: bad_signatures() counts it so that the people are told.
//
// Thread rules: a Signer or Verifier is used by one thread at a time (the caller's lock);
// Seal and Open allocate only while their buffers grow.
#pragma once

#include <atomic>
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
  // call. utime_us: the wall time to sign (0 = now). Returns false (and nothing) if the message
  // does not encode within kMaxPayloadBytes.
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
  double good_budget_per_s = 5000.0;          // good signatures per sender per second (a runaway cap)
  double failure_budget_per_s = 100.0;        // bad signatures checked per claimed sender per second
  double global_failure_budget_per_s = 400.0; // bad signatures checked per second, all senders
  int64_t counter_window = 5000;              // see Budget above
  double max_age_s = 30.0;                    // freshness of the signed wall time; 0 = not checked
                                              // (reading a recorded log)
  // A listener of rig-replay: a counter that goes back (kReplayed) is the player's seek or loop,
  // so every counter is forgotten and the packet opened once more (counter_resets() counts it).
  // Never on a live rig, where a counter that goes back is an attack.
  bool replay_listener = false;
};

// For reading a recorded log: nothing is fresh, and a file is read as fast as the disk allows.
// Counters still must increase: a log spliced from another one's packets is refused.
inline VerifierSettings RecordedLogSettings() {
  VerifierSettings s;
  s.good_budget_per_s = 1e12;
  s.failure_budget_per_s = 1e12;
  s.global_failure_budget_per_s = 1e12;
  s.max_age_s = 0.0;
  return s;
}

// For a listener of rig-replay (render-proc and operator-console --replay): recorded packets, so
// their age is not checked and a counter that goes back is a seek; everything else as live (the
// budgets hold: the replay's URL is a network like any).
inline VerifierSettings ReplayListenerSettings() {
  VerifierSettings s;
  s.max_age_s = 0.0;
  s.replay_listener = true;
  return s;
}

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
  // Forgets every counter seen (a log read again from its start).
  void ForgetCounters();
  // With replay_listener: how often a counter that went back made it forget them all.
  int64_t counter_resets() const { return counter_resets_.load(std::memory_order_relaxed); }
  // Bad signatures seen in the name of `sender` since the start (forgery attempts).
  int64_t bad_signatures(const std::string& sender) const;

 private:
  DecodeError OpenOnce(const std::string& channel, const void* data, int64_t size, int64_t now_us,
                       const uint8_t** payload, int64_t* payload_size, const RosterMember** sender,
                       std::string* detail);
  std::atomic<int64_t> counter_resets_{0};
  struct Bucket {
    double tokens = 0.0;
    int64_t refilled_us = 0;
    // Refills at rate_per_s up to twice that; true (and one token spent) if one was left.
    bool Take(int64_t now_us, double rate_per_s);
    bool Has(int64_t now_us, double rate_per_s);
  };
  struct SenderState {
    Bucket good, failures;
    int64_t bad_signatures = 0;
    std::map<std::string, int64_t> last_counter;  // per channel
  };

  Roster roster_;
  VerifierSettings settings_;
  std::map<std::string, SenderState> senders_;
  Bucket global_failures_;
  crane_msgs::lcmt_envelope envelope_;
  std::vector<uint8_t> signed_bytes_;
};

// The bytes that are signed (above), into *out (reused).
void SignedBytes(const std::string& channel, const std::string& session_id, const std::string& sender,
                 int64_t counter, int64_t utime_us, const uint8_t* payload, int64_t size, std::vector<uint8_t>* out);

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
