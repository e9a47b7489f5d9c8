#include "transport/subscriber.h"

#include <chrono>
#include <cstdio>
#include <exception>
#include <stdexcept>

namespace rig::transport {

SafeSubscriberOptions DefaultSafeSubscriberOptions() { return SafeSubscriberOptions{}; }

SafeSubscriber::SafeSubscriber(lcm::LCM* lcm, SafeSubscriberOptions options)
    : lcm_(lcm), options_(std::move(options)) {
  if (lcm_ == nullptr || !lcm_->good()) {
    throw std::invalid_argument("SafeSubscriber: the lcm::LCM instance is null or not good()");
  }
}

SafeSubscriber::~SafeSubscriber() {
  for (auto& entry : channels_) {
    if (entry.second->subscription != nullptr) lcm_->unsubscribe(entry.second->subscription);
  }
}

void SafeSubscriber::AddChannel(const std::string& channel, const char* type_name,
                                Decoder decoder) {
  if (channels_.count(channel) != 0) {
    throw std::invalid_argument("SafeSubscriber: channel '" + channel + "' already subscribed as " +
                                channels_.at(channel)->type_name + ", cannot add " + type_name);
  }
  auto state = std::make_unique<Channel>();
  state->owner = this;
  state->name = channel;
  state->type_name = type_name;
  state->decoder = std::move(decoder);
  // LCM treats the channel string as a regular expression; rig channel names have no
  // metacharacters, and an exact match is what we mean.
  state->subscription =
      lcm_->subscribeFunction<Channel*>(channel, &SafeSubscriber::OnPacket, state.get());
  if (state->subscription == nullptr) {
    throw std::runtime_error("SafeSubscriber: LCM refused to subscribe '" + channel + "'");
  }
  state->subscription->setQueueCapacity(options_.queue_capacity);
  channels_.emplace(channel, std::move(state));
}

DecodeError SafeSubscriber::Unwrap(const std::string& channel, const lcm::ReceiveBuffer& buffer,
                                   const uint8_t** data, int64_t* size, std::string* detail) {
  sender_ = nullptr;
  refused_ = DecodeError::kOk;
  if (!options_.verifier) {
    if (options_.replay_listener &&
        SafeDecode(buffer.data, buffer.data_size, &envelope_, nullptr) == DecodeError::kOk) {
      *data = envelope_.payload.data();  // a recorded envelope read without its roster: not verified
      *size = envelope_.payload_size;
      return DecodeError::kOk;
    }
    *data = static_cast<const uint8_t*>(buffer.data);
    *size = buffer.data_size;
    return DecodeError::kOk;
  }
  return options_.verifier->Open(channel, buffer.data, buffer.data_size, NowUs(), data, size, &sender_, detail);
}

void SafeSubscriber::Refuse(DecodeError reason, const std::string& detail) {
  refused_ = reason;
  refused_detail_ = detail;
}

// Called from inside lcm_handle (C code): nothing may propagate out of here.
void SafeSubscriber::OnPacket(const lcm::ReceiveBuffer* buffer, const std::string& channel_name,
                              Channel* channel) {
  SafeSubscriber& self = *channel->owner;
  DecodeError error = DecodeError::kOk;
  try {
    channel->detail.clear();
    error = channel->decoder(*buffer, &channel->detail);
  } catch (const std::exception& failure) {
    // SafeDecode does not throw, so this came from the user's handler.
    channel->accepted.fetch_add(1, std::memory_order_relaxed);
    channel->handler_failures.fetch_add(1, std::memory_order_relaxed);
    try {
      self.Log("rig_transport: handler for '" + channel_name + "' threw: " + failure.what());
    } catch (...) {
    }
    return;
  } catch (...) {
    channel->accepted.fetch_add(1, std::memory_order_relaxed);
    channel->handler_failures.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  self.sender_ = nullptr;
  if (error == DecodeError::kOk && self.refused_ != DecodeError::kOk) {
    error = self.refused_;
    channel->detail = self.refused_detail_;
    self.refused_ = DecodeError::kOk;
  }
  if (error == DecodeError::kOk) {
    channel->accepted.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  channel->rejected.fetch_add(1, std::memory_order_relaxed);
  channel->rejected_by_reason[static_cast<int>(error)].fetch_add(1, std::memory_order_relaxed);
  self.rejected_total_.fetch_add(1, std::memory_order_relaxed);

  // Rate limit: one line per channel per interval, naming how many were left out before it.
  const int64_t now = self.NowUs();
  if (channel->logged_once && now - channel->last_log_us < self.options_.log_interval_us) {
    ++channel->suppressed;
    return;
  }
  try {
    std::string line = "rig_transport: rejected " + std::to_string(buffer->data_size) +
                       "-byte packet on '" + channel_name + "' (" + channel->type_name +
                       "): " + DecodeErrorName(error) + ": " + channel->detail + " [" +
                       std::to_string(channel->rejected.load(std::memory_order_relaxed)) +
                       " rejected on this channel";
    if (channel->suppressed > 0) {
      line += ", " + std::to_string(channel->suppressed) + " not logged since the last line";
    }
    line += "]";
    self.Log(line);
  } catch (...) {
  }
  channel->logged_once = true;
  channel->last_log_us = now;
  channel->suppressed = 0;
}

namespace {
int64_t SteadyNowUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
}  // namespace

// Uses the real clock, not options_.now_us: the wait happens in the kernel on real time.
int SafeSubscriber::HandleFor(int timeout_ms, int max_messages) {
  const int64_t deadline_us = SteadyNowUs() + int64_t{timeout_ms > 0 ? timeout_ms : 0} * 1000;
  int dispatched = 0;
  while (dispatched < max_messages) {
    const int64_t remaining_us = deadline_us - SteadyNowUs();
    // Round up so that a sub-millisecond remainder still waits instead of spinning.
    const int wait_ms = remaining_us > 0 ? static_cast<int>((remaining_us + 999) / 1000) : 0;
    const int status = lcm_->handleTimeout(wait_ms);
    if (status < 0) return dispatched > 0 ? dispatched : -1;
    if (status == 0) break;  // nothing arrived before the deadline
    ++dispatched;
    if (remaining_us <= 0 && timeout_ms > 0) break;
  }
  return dispatched;
}

namespace {
template <typename Map>
const typename Map::mapped_type::element_type* Find(const Map& channels,
                                                    const std::string& channel) {
  const auto found = channels.find(channel);
  return found == channels.end() ? nullptr : found->second.get();
}
}  // namespace

int64_t SafeSubscriber::accepted(const std::string& channel) const {
  const Channel* state = Find(channels_, channel);
  return state == nullptr ? 0 : state->accepted.load(std::memory_order_relaxed);
}

int64_t SafeSubscriber::rejected(const std::string& channel) const {
  const Channel* state = Find(channels_, channel);
  return state == nullptr ? 0 : state->rejected.load(std::memory_order_relaxed);
}

int64_t SafeSubscriber::rejected(const std::string& channel, DecodeError reason) const {
  const Channel* state = Find(channels_, channel);
  const int index = static_cast<int>(reason);
  if (state == nullptr || index < 0 || index >= kDecodeErrorCount) return 0;
  return state->rejected_by_reason[index].load(std::memory_order_relaxed);
}

int64_t SafeSubscriber::handler_failures(const std::string& channel) const {
  const Channel* state = Find(channels_, channel);
  return state == nullptr ? 0 : state->handler_failures.load(std::memory_order_relaxed);
}

std::string SafeSubscriber::Summary() const {
  std::string text;
  for (const auto& entry : channels_) {
    const Channel& state = *entry.second;
    if (!text.empty()) text += '\n';
    text += state.name + " " + state.type_name + ": " +
            std::to_string(state.accepted.load(std::memory_order_relaxed)) + " accepted, " +
            std::to_string(state.rejected.load(std::memory_order_relaxed)) + " rejected";
    std::string reasons;
    for (int i = 1; i < kDecodeErrorCount; ++i) {
      const int64_t count = state.rejected_by_reason[i].load(std::memory_order_relaxed);
      if (count == 0) continue;
      if (!reasons.empty()) reasons += ", ";
      reasons += std::string(DecodeErrorName(static_cast<DecodeError>(i))) + " " +
                 std::to_string(count);
    }
    if (!reasons.empty()) text += " (" + reasons + ")";
    const int64_t failures = state.handler_failures.load(std::memory_order_relaxed);
    if (failures > 0) text += ", " + std::to_string(failures) + " handler failures";
  }
  return text;
}

void SafeSubscriber::LogSummary() const {
  const std::string text = Summary();
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    Log("rig_transport: summary: " + text.substr(start, end - start));
    start = end + 1;
  }
}

void SafeSubscriber::Log(const std::string& line) const {
  if (options_.log) {
    options_.log(line);
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
}

int64_t SafeSubscriber::NowUs() const {
  return options_.now_us ? options_.now_us() : SteadyNowUs();
}

}  // namespace rig::transport
