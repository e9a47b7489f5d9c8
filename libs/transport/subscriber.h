// SafeSubscriber: typed LCM subscriptions that survive hostile packets.
//
// lcm::LCM::subscribe<T> decodes with the generated decoder inside LCM's C dispatch, where a
// thrown std::length_error terminates the process (see safe_decode.h). SafeSubscriber subscribes
// untyped, decodes with SafeDecode, and on rejection counts the packet per channel and reason and
// logs at most one line per channel per log interval (the line says how many were suppressed).
// A handler that throws is caught and counted; nothing ever escapes into LCM.
//
// Trust: with a verifier (every process on a live rig has one, built from the session roster),
// every packet must be a signed envelope that the verifier opens (envelope.h) before the inner
// message is decoded; a handler never sees an unverified message, and sender() names the roster
// member that signed the one it is handling. A handler may still refuse what it was given
// (Refuse(): a command for a crane the sender may not drive); that packet is then counted and
// logged as rejected like any other. Without a verifier packets are plain messages: for
// in-process tests and for reading logs recorded before signing.
//
// Parameters (SafeSubscriberOptions, defaults from DefaultSafeSubscriberOptions()):
//   queue_capacity   64     packets LCM queues per channel before it drops (LCM's default: 30)
//   log_interval_us  1 s    at most one rejection line per channel per interval
//   log              stderr where the lines go
//   now_us           steady clock, microseconds (tests inject a fake)
//   verifier         null   the session's Verifier; shared so that several subscribers (or a
//                           log reader) of one process share its replay counters
//   replay_listener  false  a listener of rig-replay (a recorded session played back): build the
//                           verifier with ReplayListenerSettings() (age not checked; a counter
//                           that goes back is the player's seek: the verifier forgets them and
//                           opens the packet again, counter_resets()). Without a verifier (a
//                           replay listened to without its roster) an envelope's payload is
//                           decoded as it is, unverified, and any other packet as a plain
//                           message. Off on a live rig.
//
// Thread rules: construct, Subscribe and Handle* from one thread; handlers run on that thread
// inside Handle*. The counters are atomics: rejected(), accepted() and rejected_total() may be
// read from any thread once the subscriptions are made (e.g. by a heartbeat publisher).
#pragma once

#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "transport/envelope.h"
#include "transport/safe_decode.h"

namespace rig::transport {

struct SafeSubscriberOptions {
  int queue_capacity = 64;
  int64_t log_interval_us = 1000000;
  std::function<void(const std::string& line)> log;  // empty: one line to stderr
  std::function<int64_t()> now_us;                   // empty: std::chrono::steady_clock
  std::shared_ptr<Verifier> verifier;                // null: plain messages (see above)
  bool replay_listener = false;                      // see above
};

SafeSubscriberOptions DefaultSafeSubscriberOptions();

class SafeSubscriber {
 public:
  // Borrows `lcm`, which must outlive this object and be good().
  explicit SafeSubscriber(lcm::LCM* lcm,
                          SafeSubscriberOptions options = DefaultSafeSubscriberOptions());
  // Unsubscribes every channel.
  ~SafeSubscriber();
  SafeSubscriber(const SafeSubscriber&) = delete;
  SafeSubscriber& operator=(const SafeSubscriber&) = delete;

  // Delivers every packet on `channel` that SafeDecode<T> accepts to `handler`; the message
  // reference is valid during the call only. One type per channel: a second Subscribe on the
  // same channel throws std::invalid_argument (a wiring error, found at start-up).
  template <class T>
  void Subscribe(const std::string& channel,
                 std::function<void(const T&, const lcm::ReceiveBuffer&)> handler);

  // Dispatches packets until timeout_ms has passed or max_messages were dispatched, whichever
  // comes first; returns how many were dispatched (accepted or rejected), or -1 if LCM failed
  // before any. timeout_ms <= 0 dispatches only what is already waiting.
  int HandleFor(int timeout_ms, int max_messages = 100000);

  int64_t accepted(const std::string& channel) const;
  int64_t rejected(const std::string& channel) const;
  int64_t rejected(const std::string& channel, DecodeError reason) const;
  int64_t rejected_total() const { return rejected_total_.load(std::memory_order_relaxed); }
  // Accepted packets whose handler threw (also counted in accepted()).
  int64_t handler_failures(const std::string& channel) const;

  // During a handler: the roster member that signed the message (null without a verifier).
  const RosterMember* sender() const { return sender_; }
  // During a handler: count and log the message being handled as rejected for `reason`.
  void Refuse(DecodeError reason, const std::string& detail);
  bool verifying() const { return options_.verifier != nullptr; }
  // replay_listener: how often the verifier's counters were forgotten (the player went back).
  int64_t counter_resets() const { return options_.verifier ? options_.verifier->counter_resets() : 0; }

  // One line per channel: "world_state lcmt_world_state: 120 accepted, 3 rejected
  // (kBadArrayLength 2, kNonFinite 1)". Also written to the log by LogSummary().
  std::string Summary() const;
  void LogSummary() const;

 private:
  struct Channel;
  using Decoder = std::function<DecodeError(const lcm::ReceiveBuffer&, std::string*)>;

  void AddChannel(const std::string& channel, const char* type_name, Decoder decoder);
  // Opens the envelope (with a verifier) or passes the packet through: *data, *size are the
  // bytes to decode as the inner message.
  DecodeError Unwrap(const std::string& channel, const lcm::ReceiveBuffer& buffer, const uint8_t** data,
                     int64_t* size, std::string* detail);
  static void OnPacket(const lcm::ReceiveBuffer* buffer, const std::string& channel_name,
                       Channel* channel);
  void Log(const std::string& line) const;
  int64_t NowUs() const;

  lcm::LCM* lcm_;
  SafeSubscriberOptions options_;
  std::map<std::string, std::unique_ptr<Channel>> channels_;
  std::atomic<int64_t> rejected_total_{0};
  const RosterMember* sender_ = nullptr;  // during a handler
  DecodeError refused_ = DecodeError::kOk;  // set by Refuse() during a handler
  std::string refused_detail_;
  crane_msgs::lcmt_envelope envelope_;  // replay_listener without a verifier: the one opened last
};

// Per-channel state; the address is LCM's callback context, so it never moves.
struct SafeSubscriber::Channel {
  SafeSubscriber* owner = nullptr;
  std::string name;
  std::string type_name;
  Decoder decoder;
  lcm::Subscription* subscription = nullptr;
  std::atomic<int64_t> accepted{0};
  std::atomic<int64_t> rejected{0};
  std::atomic<int64_t> handler_failures{0};
  std::atomic<int64_t> rejected_by_reason[kDecodeErrorCount] = {};
  int64_t last_log_us = 0;       // when the last line was written; 0 = never
  bool logged_once = false;
  int64_t suppressed = 0;        // lines not written since the last one
  std::string detail;            // reused between packets
};

template <class T>
void SafeSubscriber::Subscribe(const std::string& channel,
                               std::function<void(const T&, const lcm::ReceiveBuffer&)> handler) {
  // One message object per channel, reused so that steady traffic does not reallocate.
  auto message = std::make_shared<T>();
  AddChannel(channel, T::getTypeName(),
             [this, channel, message, handler = std::move(handler)](const lcm::ReceiveBuffer& buffer,
                                                                    std::string* detail) {
               const uint8_t* data = nullptr;
               int64_t size = 0;
               DecodeError error = Unwrap(channel, buffer, &data, &size, detail);
               if (error != DecodeError::kOk) return error;
               error = SafeDecode<T>(data, size, message.get(), detail);
               if (error == DecodeError::kOk && handler) handler(*message, buffer);
               return error;
             });
}

}  // namespace rig::transport
