// Live input: subscribes untyped to world_state and scene_description (every packet goes
// through the SiteFeed, which verifies it against the session roster before decoding) and
// publishes render-proc's heartbeat at 2 Hz, signed with its own roster key.
#pragma once

#include <chrono>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <string>

#include "render/site_feed.h"
#include "transport/publisher.h"

namespace rig::render {

class LcmInput {
 public:
  // flag_url empty = the roster's URL (ttl above 1 refused). Installs a verifier of the roster
  // in `feed`. False with *error on failure.
  bool Start(const std::string& flag_url, const transport::SessionIdentity& identity, SiteFeed* feed,
             std::string* error);
  // Listens to rig-replay: flag_url empty = transport::kReplayLcmUrl; no key, no heartbeat; with
  // a roster (may be null) the recorded envelopes are verified with ReplayListenerSettings
  // (signed, of this session, by physics; their age not checked); the feed is put in replay mode.
  bool StartReplay(const std::string& flag_url, const transport::Roster* roster, SiteFeed* feed, std::string* error);
  // Handles every packet that is waiting, waiting at most max_wait_ms for the first one.
  void Poll(int max_wait_ms);
  // Publishes a heartbeat if half a second passed since the last one.
  void MaybePublishHeartbeat(double rate_hz, int64_t rejected_packets);

 private:
  static void Handle(const lcm::ReceiveBuffer* buffer, const std::string& channel, SiteFeed* feed);

  std::unique_ptr<lcm::LCM> lcm_;
  std::unique_ptr<transport::Publisher> publisher_;
  std::chrono::steady_clock::time_point last_heartbeat_{};
  std::string station_id_;
};

}  // namespace rig::render
