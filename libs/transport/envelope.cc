#include "transport/envelope.h"

#include <sodium.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace rig::transport {
namespace {

constexpr char kDomain[] = "crane-rig envelope v1";

int64_t WallNowUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// Copies `size` bytes to *at and advances it.
void Put(uint8_t** at, const void* bytes, size_t size) {
  std::memcpy(*at, bytes, size);
  *at += size;
}

DecodeError Refuse(DecodeError error, std::string* detail, const std::string& what) {
  if (detail != nullptr) *detail = what;
  return error;
}

}  // namespace

void SignedBytes(const std::string& channel, const std::string& session_id, const std::string& sender,
                 int64_t counter, int64_t utime_us, const uint8_t* payload, int64_t size, std::vector<uint8_t>* out) {
  // Every string with its NUL, so that no two field splits give the same bytes.
  out->resize(sizeof kDomain + channel.size() + 1 + session_id.size() + 1 + sender.size() + 1 + 16 +
              static_cast<size_t>(size));
  uint8_t* at = out->data();
  Put(&at, kDomain, sizeof kDomain);
  Put(&at, channel.c_str(), channel.size() + 1);
  Put(&at, session_id.c_str(), session_id.size() + 1);
  Put(&at, sender.c_str(), sender.size() + 1);
  for (int64_t value : {counter, utime_us}) {
    for (int shift = 56; shift >= 0; shift -= 8) *at++ = static_cast<uint8_t>(static_cast<uint64_t>(value) >> shift);
  }
  if (size > 0) Put(&at, payload, static_cast<size_t>(size));
}

Signer::Signer(const Roster& roster, MemberKey key, int64_t first_counter)
    : key_(std::move(key)), session_id_(roster.session_id), counter_(first_counter > 0 ? first_counter : WallNowUs()) {
  InitSodium();
  const RosterMember* member = roster.Find(key_.id);
  if (member == nullptr) throw std::invalid_argument("key '" + key_.id + "' is not a member of the roster");
  if (member->public_key != key_.public_key()) {
    throw std::invalid_argument("key '" + key_.id + "' does not match its public key in the roster");
  }
  envelope_.session_id = session_id_;
  envelope_.sender = key_.id;
}

bool Signer::SealBytes(const std::string& channel, const uint8_t* payload, int64_t size, int64_t utime_us,
                       const std::vector<uint8_t>** out) {
  if (size < 0 || size > kMaxPayloadBytes) return false;
  envelope_.utime = utime_us != 0 ? utime_us : WallNowUs();
  envelope_.counter = ++counter_;
  envelope_.payload_size = static_cast<int32_t>(size);
  envelope_.payload.assign(payload, payload + size);
  SignedBytes(channel, session_id_, key_.id, envelope_.counter, envelope_.utime, payload, size, &signed_bytes_);
  crypto_sign_detached(envelope_.signature, nullptr, signed_bytes_.data(), signed_bytes_.size(), key_.secret.data());
  const int encoded = envelope_.getEncodedSize();
  envelope_bytes_.resize(static_cast<size_t>(encoded));
  if (envelope_.encode(envelope_bytes_.data(), 0, encoded) != encoded) return false;
  *out = &envelope_bytes_;
  return true;
}

bool Verifier::Bucket::Has(int64_t now_us, double rate_per_s) {
  if (refilled_us == 0) {
    tokens = 2.0 * rate_per_s;
  } else if (now_us > refilled_us) {
    tokens = std::min(2.0 * rate_per_s, tokens + (now_us - refilled_us) * 1e-6 * rate_per_s);
  }
  refilled_us = std::max(refilled_us, now_us);
  return tokens >= 1.0;
}

bool Verifier::Bucket::Take(int64_t now_us, double rate_per_s) {
  if (!Has(now_us, rate_per_s)) return false;
  tokens -= 1.0;
  return true;
}

void Verifier::ForgetCounters() {
  for (auto& [id, state] : senders_) state.last_counter.clear();
}

Verifier::Verifier(Roster roster, VerifierSettings settings) : roster_(std::move(roster)), settings_(settings) {
  InitSodium();
  for (const RosterMember& m : roster_.members) senders_[m.id];
}

int64_t Verifier::bad_signatures(const std::string& sender) const {
  auto it = senders_.find(sender);
  return it == senders_.end() ? 0 : it->second.bad_signatures;
}

DecodeError Verifier::Open(const std::string& channel, const void* data, int64_t size, int64_t now_us,
                           const uint8_t** payload, int64_t* payload_size, const RosterMember** sender,
                           std::string* detail) {
  const DecodeError e = OpenOnce(channel, data, size, now_us, payload, payload_size, sender, detail);
  if (e != DecodeError::kReplayed || !settings_.replay_listener) return e;
  ForgetCounters();  // rig-replay went back: a seek or a loop
  counter_resets_.fetch_add(1, std::memory_order_relaxed);
  if (detail != nullptr) detail->clear();
  return OpenOnce(channel, data, size, now_us, payload, payload_size, sender, detail);
}

DecodeError Verifier::OpenOnce(const std::string& channel, const void* data, int64_t size, int64_t now_us,
                               const uint8_t** payload, int64_t* payload_size, const RosterMember** sender,
                               std::string* detail) {
  std::string decode_detail;
  if (SafeDecode(data, size, &envelope_, &decode_detail) != DecodeError::kOk) {
    return Refuse(DecodeError::kUnsigned, detail, "not a signed envelope (" + decode_detail + ")");
  }
  const crane_msgs::lcmt_envelope& e = envelope_;
  if (e.session_id != roster_.session_id) {
    return Refuse(DecodeError::kWrongSession, detail, "session '" + e.session_id + "' is not this session");
  }
  const RosterMember* member = roster_.Find(e.sender);
  if (member == nullptr) return Refuse(DecodeError::kUnknownSender, detail, "sender '" + e.sender + "' is not in the roster");
  if (!MayPublish(member->role, channel)) {
    return Refuse(DecodeError::kNotAllowed, detail,
                  std::string(RoleName(member->role)) + " '" + e.sender + "' may not publish on " + channel);
  }
  if (settings_.max_age_s > 0.0) {
    const double age_s = (WallNowUs() - e.utime) * 1e-6;
    if (age_s > settings_.max_age_s || age_s < -settings_.max_age_s) {
      return Refuse(DecodeError::kReplayed, detail,
                    "signed " + std::to_string(static_cast<int64_t>(age_s)) + " s ago by '" + e.sender +
                        "' (allowed: " + std::to_string(static_cast<int>(settings_.max_age_s)) + " s)");
    }
  }
  SenderState& state = senders_[e.sender];
  auto last = state.last_counter.find(channel);
  const bool known = last != state.last_counter.end();
  if (known && e.counter <= last->second) {
    return Refuse(DecodeError::kReplayed, detail,
                  "counter " + std::to_string(e.counter) + " from '" + e.sender + "' is not newer than " +
                      std::to_string(last->second));
  }
  // While forgeries in this sender's name exhaust its failure budget, only an envelope where its
  // genuine next one would be is still worth a signature check.
  const bool plausible = known && e.counter - last->second <= settings_.counter_window;
  const bool may_fail = state.failures.Has(now_us, settings_.failure_budget_per_s) &&
                        global_failures_.Has(now_us, settings_.global_failure_budget_per_s);
  if (!may_fail && !plausible) {
    return Refuse(DecodeError::kRateLimited, detail, "'" + e.sender + "' is over its bad-signature budget");
  }
  if (!state.good.Has(now_us, settings_.good_budget_per_s)) {
    return Refuse(DecodeError::kRateLimited, detail, "'" + e.sender + "' sends more than its budget");
  }
  SignedBytes(channel, e.session_id, e.sender, e.counter, e.utime, e.payload.data(), e.payload_size, &signed_bytes_);
  if (crypto_sign_verify_detached(e.signature, signed_bytes_.data(), signed_bytes_.size(),
                                  member->public_key.data()) != 0) {
    ++state.bad_signatures;
    state.failures.Take(now_us, settings_.failure_budget_per_s);
    global_failures_.Take(now_us, settings_.global_failure_budget_per_s);
    return Refuse(DecodeError::kBadSignature, detail, "bad signature for sender '" + e.sender + "'");
  }
  state.good.Take(now_us, settings_.good_budget_per_s);
  state.last_counter[channel] = e.counter;
  *payload = e.payload.data();
  *payload_size = e.payload_size;
  *sender = member;
  return DecodeError::kOk;
}

}  // namespace rig::transport
