#include "render/site_feed.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/decode.h"
#include "transport/safe_decode.h"

namespace rig::render {

bool SiteFeed::Open(const std::string& channel, const void* data, int64_t size, const void** inner,
                    int64_t* inner_size) {
  if (verifier_ != nullptr) {
    const uint8_t* payload = nullptr;
    const transport::RosterMember* sender = nullptr;
    std::string why;
    const int64_t now_us =
        std::chrono::duration_cast<std::chrono::microseconds>(Clock::now().time_since_epoch()).count();
    // A listener of rig-replay has ReplayListenerSettings: the verifier takes a counter that goes
    // back as the player's seek itself.
    const transport::DecodeError e = verifier_->Open(channel, data, size, now_us, &payload, inner_size, &sender, &why);
    if (e != transport::DecodeError::kOk) {
      Reject(channel, std::string(transport::DecodeErrorName(e)) + ": " + why);
      return false;
    }
    *inner = payload;
    return true;
  }
  // A log without a roster: an envelope's payload as it is, or a plain message of an old log.
  if (transport::SafeDecode(data, size, &envelope_scratch_, nullptr) == transport::DecodeError::kOk) {
    *inner = envelope_scratch_.payload.data();
    *inner_size = envelope_scratch_.payload_size;
  } else {
    *inner = data;
    *inner_size = size;
  }
  return true;
}

bool SiteFeed::ReplaySeek(const crane_msgs::lcmt_world_state& w) {
  const bool first = epoch_ < 0;
  // A state that goes back, or skips more than three state intervals (the player's seeks land on
  // recorded states; interpolating across the gap would draw a moment that never was). The same
  // sim time again (physics republishes while paused) is no seek: Push drops it.
  const int64_t gap = states_.has_state() ? w.utime - states_.latest_utime() : 0;
  // Between the last two states that came in order; before two came, 1/3 s (world states are
  // published at 60 Hz; even at a time scale of 10 they lie 1/6 s of sim apart).
  const int64_t interval = replay_gap_us_ > 0 ? replay_gap_us_ : 333333;
  const bool jump = !first && (w.boot_id != boot_id_ || w.epoch != epoch_ || gap < 0 ||
                               gap > 3 * interval || gap > kMaxTimeJumpS * 1e6);
  if (!first && !jump) {
    if (gap > 0) replay_gap_us_ = gap;
    return false;
  }
  states_.Reset();
  if (!first) {
    std::fprintf(stderr, "render-proc: replay moved: drawing from sim t = %.2f s\n", static_cast<double>(w.utime) * 1e-6);
  }
  boot_id_ = w.boot_id;
  epoch_ = w.epoch;
  ++epochs_;
  replay_prev_utime_ = 0;
  return true;
}

void SiteFeed::ObserveReplayRate(int64_t utime) {
  const Clock::time_point now = Clock::now();
  const double wall_s = std::chrono::duration<double>(now - replay_prev_arrival_).count();
  if (replay_prev_utime_ > 0 && utime > replay_prev_utime_ && wall_s > 1e-4 && wall_s < 1.0) {
    const double rate = 1e-6 * static_cast<double>(utime - replay_prev_utime_) / wall_s;
    real_time_factor_ = 0.9 * real_time_factor_ + 0.1 * std::clamp(rate, 0.01, 1000.0);
  }
  replay_prev_utime_ = utime;
  replay_prev_arrival_ = now;
}

bool SiteFeed::AcceptEpoch(const crane_msgs::lcmt_world_state& w) {
  if (replay_ && ReplaySeek(w)) return true;
  if (w.boot_id == boot_id_ && w.epoch < epoch_) {  // sent before the backtrack, arrived after it
    Reject(kWorldStateChannel, "a state of epoch " + std::to_string(w.epoch) + " after epoch " + std::to_string(epoch_) +
                                   " (from before the backtrack): not drawn");
    return false;
  }
  if (w.boot_id != boot_id_ || w.epoch != epoch_) {
    if (epoch_ >= 0) {
      states_.Reset();  // restart or backtrack: draw the new epoch at once
      std::fprintf(stderr, "render-proc: %s: drawing the new world from sim t = %.2f s\n",
                   w.boot_id != boot_id_ ? "physics restarted" : "backtrack", static_cast<double>(w.utime) * 1e-6);
    }
    boot_id_ = w.boot_id;
    epoch_ = w.epoch;
    ++epochs_;
    return true;
  }
  const int64_t max_jump_us = static_cast<int64_t>(kMaxTimeJumpS * 1e6);
  if (states_.has_state() && w.utime - states_.latest_utime() > max_jump_us) {
    const bool agrees = far_run_ > 0 && w.utime > far_last_utime_ && w.utime - far_last_utime_ <= max_jump_us;
    far_run_ = agrees ? far_run_ + 1 : 1;
    far_last_utime_ = w.utime;
    const bool after_gap = Clock::now() - latest_arrival_ > std::chrono::seconds(1);
    if (!after_gap && far_run_ < kReanchorAfter) {
      Reject(kWorldStateChannel, "sim time jumps " + std::to_string((w.utime - states_.latest_utime()) / 1000000) +
                                     " s ahead of the newest state: refused");
      return false;
    }
    states_.Reset();  // a real jump (after a gap, or confirmed by the states that follow): adopt it
    std::fprintf(stderr, "render-proc: sim time jumped to t = %.2f s: drawing from there\n",
                 static_cast<double>(w.utime) * 1e-6);
  }
  far_run_ = 0;
  return true;
}

void SiteFeed::OnPacket(const std::string& channel, const void* packet, int64_t packet_size) {
  std::string why;
  if (channel != kWorldStateChannel && channel != kSceneChannel) return;
  const void* data = nullptr;
  int64_t size = 0;
  if (!Open(channel, packet, packet_size, &data, &size)) return;
  if (channel == kWorldStateChannel) {
    if (!DecodeOrReject(data, size, &world_scratch_, &why)) {
      Reject(channel, why);
      return;
    }
    if (!accept_states_ || !AcceptEpoch(world_scratch_)) {
      return;
    }
    if (!states_.Push(world_scratch_)) {
      ++out_of_order_;  // older or repeated sim time: not an error, not drawn either
      return;
    }
    latest_arrival_ = Clock::now();
    latest_world_ = world_scratch_;  // assignment reuses the vectors' storage
    has_world_ = true;
    if (replay_) {
      ObserveReplayRate(world_scratch_.utime);
    } else if (std::isfinite(world_scratch_.real_time_factor) && world_scratch_.real_time_factor > 0.0) {
      real_time_factor_ = world_scratch_.real_time_factor;
    }
  } else if (channel == kSceneChannel) {
    // All chunks repeat every second. Once the scene is complete, a chunk whose scene_hash
    // (bytes 16..23, after the fingerprint and utime) matches it is skipped undecoded: decoding
    // ~56 KB per chunk for nothing costs frame time. Only skipping hinges on these unchecked
    // bytes; anything else is decoded and checked in full.
    if (scene_.complete() && size >= 24) {
      const uint8_t* p = static_cast<const uint8_t*>(data);
      uint64_t hash = 0;
      for (int i = 16; i < 24; ++i) {
        hash = (hash << 8) | p[i];
      }
      if (static_cast<int64_t>(hash) == scene_.scene_hash()) {
        return;
      }
    }
    if (!DecodeOrReject(data, size, &scene_scratch_, &why)) {
      Reject(channel, why);
      return;
    }
    if (scene_.Add(scene_scratch_, &why) == SceneAssembler::AddResult::kRejected) {
      Reject(channel, why);
    }
  }
}

void SiteFeed::Reject(const std::string& channel, const std::string& why) {
  ++rejected_;
  const Clock::time_point now = Clock::now();
  if (now - log_window_start_ > std::chrono::seconds(1)) {
    log_window_start_ = now;
    log_lines_in_window_ = 0;
  }
  if (log_lines_in_window_ >= kMaxLogLines) {
    ++suppressed_;
    return;
  }
  ++log_lines_in_window_;
  if (suppressed_ > 0) {
    std::fprintf(stderr, "render-proc: rejected packet on '%s' (%lld total, %lld not logged): %s\n", channel.c_str(),
                 static_cast<long long>(rejected_), static_cast<long long>(suppressed_), why.c_str());
    suppressed_ = 0;
  } else {
    std::fprintf(stderr, "render-proc: rejected packet on '%s' (%lld total): %s\n", channel.c_str(),
                 static_cast<long long>(rejected_), why.c_str());
  }
}

}  // namespace rig::render
