// What the console knows about the site: the latest world state, the physics link, recent
// events and heartbeats, and the banners that follow from them. Pure logic on a monotonic clock
// in microseconds (the caller's); no LCM, no UI. Not thread-safe: one thread feeds and reads it.
//
// Physics link: kWaiting until the first world state, kUp while world states keep arriving,
// kLost once none came for link_timeout_s (1 s). Each kUp -> kLost transition is one loss.
//
// Epochs: a world state from a new physics boot (boot_id changed: physics-proc restarted, the
// world was reset), or with a newer epoch (a backtrack) starts a new epoch (a state of an older
// epoch, or older than the last one in the same epoch, arrived out of order and is refused and
// counted): TakeEpochChange() reports it once, with the reason, and the consoles act on it (hold,
// drop the claim, interrupt a plan). A state more than max_time_jump_s of sim time ahead of the
// last one (same boot and epoch) is refused and counted, not adopted: one stray far-future state
// must not freeze a console or end a plan. The console re-anchors on a jump that is real: the
// first state after the link was lost (physics ran on at a high time scale while the console
// saw nothing), or kReanchorAfter consecutive far states that agree with each other.
//
// Events: every lcmt_alarm from "events" (OnEvent), and each alarm that physics raises only
// inside the world state (RaisedOnlyInWorldState: LMI, tandem, guard, clearance) when it appears
// there: once per code, crane, part and severity, and again only after it has been gone for
// kAlarmRepeatS of sim time (a clearance hovering at its threshold is not logged at 60 Hz).
//
// Rate: world states adopted per second, over the last whole second of the caller's clock.
//
// Replay mode (set_replay: a console fed by rig-replay, which plays a recorded session with seeks
// and loops): a world state of another boot or epoch, of an earlier sim time, or more than three
// state intervals ahead of the last one (the last gap between two states in order; 1/3 s before
// two came) is a seek of the player, never refused: it is adopted at once, and what depends on
// continuity is reset (the alarm repeat table, the far-future run, the state interval: a shorter
// gap sets it at once, a longer one that is no seek moves it a quarter of the way). Events
// whose sim time lies after the new time leave the list (the recording had not shown them yet
// there; those before it stay as they were shown), and the list says "replay moved to sim T s";
// TakeEpochChange() reports the same text once. The same sim time again (a paused session
// republishing) is no seek. The banners then describe a recording (ReplayBanners below): no
// claim, no keys to press. Nothing is refused in replay mode.
//
// Heartbeats are kept per signer and process (the signer from the verified envelope, so that a
// member cannot fill the table in others' names), at most kMaxHeartbeatSources of them.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "console/crane_figures.h"
#include "crane_msgs/lcmt_alarm.hpp"
#include "crane_msgs/lcmt_heartbeat.hpp"
#include "crane_msgs/lcmt_world_state.hpp"

namespace rig::console {

enum class LinkState { kWaiting, kUp, kLost };
const char* LinkStateName(LinkState state);  // "waiting", "up", "lost"

// The physics link in words a person reads: "physics: up, 60 world states/s,\nreal-time factor
// 1.00 (sim s per wall s)" (two lines: a narrow panel would break the number); "physics: LOST - no world state for 2.5
// s"; "physics: waiting for the first world state". real_time_factor: lcmt_world_state.real_time_factor; age_s: since
// the last world state.
std::string PhysicsStatusText(LinkState link, double world_states_per_s, double real_time_factor, double age_s);

struct Banner {
  Level level = Level::kInfo;
  std::string text;
  bool replay = false;  // the REPLAY banner of replay mode (drawn in its own colour)
};

// The console's own controls, which banners also depend on.
struct LocalControls {
  bool e_stop = false;            // the console's e-stop request is latched
  bool dead_man = false;          // enable held now
  bool awaiting_neutral = false;  // sticks held neutral after a link loss (CommandBuilder)
  bool scripted = false;          // a plan drives the sticks (no dead-man hint)
  bool claimed = true;            // the console asks for its crane (claim key pressed)
  bool e_stop_unconfirmed = false;  // pressed here more than 0.5 s ago, yet physics shows no latch
  int deflected_mask = 0;         // sticks off neutral now, bit per crane::Axis (the interlock
                                  // banner names only the axes the operator must bring back)
};

// The keyboard keys the banners and the help name (window_ui.cc binds them).
struct KeyNames {
  static constexpr const char* kDeadMan = "SPACE";
  static constexpr const char* kEStop = "E";
  static constexpr const char* kReset = "BACKSPACE";
  static constexpr const char* kClaim = "C";
  static constexpr const char* kReleaseClaim = "X";
};

struct EventEntry {
  int64_t received_us = 0;  // the caller's clock
  crane_msgs::lcmt_alarm alarm;
  bool from_world_state = false;  // an active alarm as it appeared in the world state
  bool replay_seek = false;       // replay mode: "replay moved to sim T s" (alarm.utime T, alarm.text)
};

struct HeartbeatEntry {
  int64_t received_us = 0;
  crane_msgs::lcmt_heartbeat heartbeat;
};

class ConsoleModel {
 public:
  static constexpr size_t kMaxEvents = 32;  // events kept, newest first
  static constexpr size_t kMaxHeartbeatSources = 32;
  static constexpr int kReanchorAfter = 10;
  static constexpr double kAlarmRepeatS = 2.0;  // sim s an active alarm must be gone to be logged again
  static constexpr size_t kMaxActiveAlarmKeys = 64;
  static constexpr int kReplaySeekIntervals = 3;      // a replay jump of more state intervals is a seek
  static constexpr int64_t kReplayFirstIntervalUs = 333333;  // the interval before two states came

  ConsoleModel(int own_crane, std::string station_id, double link_timeout_s = 1.0, double max_time_jump_s = 30.0);

  // False (and nothing changed) for a state refused as a time jump.
  bool OnWorldState(const crane_msgs::lcmt_world_state& world, int64_t now_us);
  // The reason of a new epoch since the last call ("physics restarted", "backtrack"; in replay
  // mode "replay moved to sim T s"), or empty.
  std::string TakeEpochChange();
  // Replay mode (see above). Set before the first world state.
  void set_replay(bool replay) { replay_ = replay; }
  bool replay() const { return replay_; }
  int64_t replay_seeks() const { return replay_seeks_; }
  // The lowest and highest sim time (us) of the states adopted; 0 before the first.
  int64_t lowest_utime() const { return lowest_utime_; }
  int64_t highest_utime() const { return highest_utime_; }
  int64_t physics_restarts() const { return physics_restarts_; }
  int64_t refused_time_jumps() const { return refused_time_jumps_; }
  int64_t refused_out_of_order() const { return refused_out_of_order_; }
  int64_t time_jump_reanchors() const { return reanchors_; }
  // Lists the event if ShownInEventList(code); counts it in any case.
  void OnEvent(const crane_msgs::lcmt_alarm& alarm, int64_t now_us);
  // signer: the roster id that signed it ("" for tests of plain messages).
  void OnHeartbeat(const crane_msgs::lcmt_heartbeat& heartbeat, const std::string& signer, int64_t now_us);
  // Applies the link timeout. Call every loop, after the handlers.
  void Tick(int64_t now_us);

  LinkState link() const { return link_; }
  bool link_ok() const { return link_ == LinkState::kUp; }
  // Seconds since the last world state, or -1 if none yet.
  double world_state_age_s(int64_t now_us) const;

  // Null until the first world state.
  const crane_msgs::lcmt_world_state* world() const { return has_world_ ? &world_ : nullptr; }
  // The crane whose crane_index is own / the other one; null if the world state lacks it.
  const crane_msgs::lcmt_crane_state* own_crane() const;
  const crane_msgs::lcmt_crane_state* partner_crane() const;
  // True if another station owns the console's crane.
  bool owned_by_other() const;

  const std::deque<EventEntry>& events() const { return events_; }
  // Latest heartbeat per "signer/process", e.g. "physics/physics-proc".
  const std::map<std::string, HeartbeatEntry>& heartbeats() const { return heartbeats_; }

  // Banners, most severe first. now_us ages the link-lost text. In replay mode ReplayBanners().
  std::vector<Banner> Banners(const LocalControls& local, int64_t now_us) const;
  // Replay mode: the REPLAY banner first (the sim time, or what the player is doing), then what
  // the recorded world state shows (session state, e-stop, LMI, tandem), no key hints.
  std::vector<Banner> ReplayBanners(int64_t now_us) const;
  // The banners of the world state itself (the own crane missing, stopped, finished, paused),
  // live and in a replay.
  void AddWorldBanners(std::vector<Banner>* danger, std::vector<Banner>* info) const;

  int own_crane_index() const { return own_crane_; }
  const std::string& station_id() const { return station_id_; }
  int64_t world_states_received() const { return world_states_; }
  int64_t events_received() const { return events_received_; }
  int64_t heartbeats_received() const { return heartbeats_received_; }
  int64_t link_losses() const { return link_losses_; }
  // World states adopted per second over the last whole second (0 until one has passed).
  double world_state_rate_hz() const { return world_state_rate_hz_; }
  // Active alarms logged as events when they appeared in the world state.
  int64_t alarms_raised() const { return alarms_raised_; }

 private:
  const crane_msgs::lcmt_crane_state* CraneWithIndex(int index) const;
  void LogRaisedAlarms(const crane_msgs::lcmt_world_state& world, int64_t now_us);
  // Replay mode: true (and the continuity reset, the event list trimmed) if `world` is a seek.
  bool ReplaySeek(const crane_msgs::lcmt_world_state& world, int64_t now_us);
  void ListEvent(const EventEntry& entry);

  int own_crane_;
  std::string station_id_;
  int64_t link_timeout_us_;
  int64_t max_time_jump_us_;
  std::string epoch_change_;
  bool restarted_ = false;  // a restart was seen: the banner says so until the crane is claimed again
  int64_t physics_restarts_ = 0;
  int64_t refused_time_jumps_ = 0, refused_out_of_order_ = 0;
  int64_t reanchors_ = 0;
  int far_run_ = 0;             // consecutive far-future states that agree with each other
  int64_t far_last_utime_ = 0;  // the newest of them
  crane_msgs::lcmt_world_state world_;
  bool has_world_ = false;
  int64_t last_world_us_ = 0;
  LinkState link_ = LinkState::kWaiting;
  std::deque<EventEntry> events_;
  std::map<std::string, HeartbeatEntry> heartbeats_;
  int64_t world_states_ = 0;
  int64_t events_received_ = 0;
  int64_t heartbeats_received_ = 0;
  int64_t link_losses_ = 0;
  int64_t rate_window_start_us_ = -1;
  int64_t rate_window_states_ = 0;
  double world_state_rate_hz_ = 0.0;
  std::map<std::string, int64_t> active_alarms_;  // code/crane/part/severity -> sim utime last seen
  int64_t alarms_raised_ = 0;
  bool replay_ = false;
  int64_t replay_seeks_ = 0;
  int64_t replay_interval_us_ = 0;  // sim time between the last two states in order (0: not known)
  int64_t lowest_utime_ = 0, highest_utime_ = 0;
};

}  // namespace rig::console
