#include "render/site_feed.h"

#include <cmath>
#include <cstdio>

#include "render/decode.h"

namespace rig::render {

void SiteFeed::OnPacket(const std::string& channel, const void* data, int64_t size) {
  std::string why;
  if (channel == kWorldStateChannel) {
    if (!DecodeOrReject(data, size, &world_scratch_, &why)) {
      Reject(channel, why);
      return;
    }
    if (!accept_states_) {
      return;
    }
    if (!states_.Push(world_scratch_)) {
      ++out_of_order_;  // older or repeated sim time: not an error, not drawn either
      return;
    }
    latest_arrival_ = Clock::now();
    if (std::isfinite(world_scratch_.real_time_factor) && world_scratch_.real_time_factor > 0.0) {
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
