// Where packets enter render-proc, from the network or from a log: opens their signed envelope,
// decodes them, files scene chunks with the SceneAssembler and world states with the
// StateInterpolator, and counts and reports (rate-limited, one line each) what it rejects.
// Owned by the render loop thread.
//
// Trust: live input has a verifier (the session roster): a packet that is not a valid envelope
// signed by physics for this session is rejected. A log read without a roster is unwrapped
// without verification (the file was chosen by the user; logs recorded before signing, with
// plain messages, still play); with a roster it is verified like live input.
// Epochs: a world state of another physics boot or a newer epoch (restart, backtrack) drops what
// was interpolated and is drawn at once; one of an older epoch of the same boot (sent before the
// backtrack, delivered after it) is refused; one more than kMaxTimeJumpS ahead of the newest state in the
// same epoch is refused (a stray far-future state must not freeze the view), unless it comes
// after a second without states (physics ran on while this station saw nothing) or
// kReanchorAfter consecutive far states agree with each other: then the view jumps there.
// Replay mode (fed by rig-replay): a state of another epoch or boot, of an earlier sim time, or
// more than three state intervals ahead is a seek or a loop of the player: the view jumps there at
// once (a screenshot waiting for a sim time is not interpolated across it); a
// signature counter that goes back is a seek too (the counters are forgotten and the packet
// opened again); the real-time factor is the one observed (the player's speed), not the recorded.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "crane_msgs/lcmt_scene_description.hpp"
#include "crane_msgs/lcmt_world_state.hpp"
#include "render/interpolation.h"
#include "render/scene_cache.h"
#include "transport/envelope.h"

namespace rig::render {

// The same names as libs/transport/channels.h (not included here so that rig_render builds
// without libs/transport).
inline constexpr const char* kWorldStateChannel = "world_state";
inline constexpr const char* kSceneChannel = "scene_description";
inline constexpr const char* kHeartbeatChannel = "heartbeat";

class SiteFeed {
 public:
  using Clock = std::chrono::steady_clock;

  static constexpr double kMaxTimeJumpS = 30.0;
  static constexpr int kReanchorAfter = 10;

  // Every packet must be an envelope this verifier opens (live input, or a log with a roster).
  void set_verifier(std::shared_ptr<transport::Verifier> verifier) { verifier_ = std::move(verifier); }
  void set_replay(bool replay) { replay_ = replay; }
  bool replay() const { return replay_; }
  transport::Verifier* verifier() const { return verifier_.get(); }

  // One packet as received. Other channels are ignored. Never throws.
  void OnPacket(const std::string& channel, const void* data, int64_t size);
  int64_t epochs_seen() const { return epochs_; }

  // While false, world states are decoded but not kept (used to finish a scene after a
  // screenshot's state has been taken).
  void set_accept_states(bool accept) { accept_states_ = accept; }

  const SceneAssembler& scene() const { return scene_; }
  const StateInterpolator& states() const { return states_; }
  // The newest world state accepted (the HUD's source: alarms, loads, clearances, run state).
  // Default-constructed until the first one arrives (then has_world() is true).
  const crane_msgs::lcmt_world_state& latest_world() const { return latest_world_; }
  bool has_world() const { return has_world_; }
  StateInterpolator& mutable_states() { return states_; }
  int64_t rejected_packets() const { return rejected_; }
  int64_t out_of_order_states() const { return out_of_order_; }
  double real_time_factor() const { return real_time_factor_; }
  Clock::time_point latest_state_arrival() const { return latest_arrival_; }

  // Reports one rejected packet: counted, and logged to stderr unless more than kMaxLogLines
  // were logged in the last second (the next line then says how many were not).
  void Reject(const std::string& channel, const std::string& why);

 private:
  static constexpr int kMaxLogLines = 5;

  SceneAssembler scene_;
  StateInterpolator states_;
  crane_msgs::lcmt_world_state world_scratch_;
  crane_msgs::lcmt_world_state latest_world_;
  bool has_world_ = false;
  crane_msgs::lcmt_scene_description scene_scratch_;
  bool accept_states_ = true;
  // The inner message's bytes: opened by the verifier, unwrapped, or the packet itself (a plain
  // message in an old log). False (and rejected) if the verifier refuses it.
  bool Open(const std::string& channel, const void* data, int64_t size, const void** inner, int64_t* inner_size);
  // A world state of a new boot or epoch resets the interpolation; a far-future one is refused.
  bool AcceptEpoch(const crane_msgs::lcmt_world_state& world);
  // Replay mode: true (and the view reset) if `world` is a seek of the player.
  bool ReplaySeek(const crane_msgs::lcmt_world_state& world);
  void ObserveReplayRate(int64_t utime);

  std::shared_ptr<transport::Verifier> verifier_;
  bool replay_ = false;
  int64_t replay_prev_utime_ = 0;
  int64_t replay_gap_us_ = 0;  // sim time between the last two states in order (0: not known yet)
  Clock::time_point replay_prev_arrival_{};
  crane_msgs::lcmt_envelope envelope_scratch_;
  int64_t boot_id_ = 0;
  int32_t epoch_ = -1;
  int64_t epochs_ = 0;
  int64_t rejected_ = 0;
  int64_t out_of_order_ = 0;
  double real_time_factor_ = 1.0;
  Clock::time_point latest_arrival_{};
  Clock::time_point log_window_start_{};
  int log_lines_in_window_ = 0;
  int64_t suppressed_ = 0;
  int far_run_ = 0;             // consecutive far-future states that agree with each other
  int64_t far_last_utime_ = 0;  // the newest of them
};

}  // namespace rig::render
