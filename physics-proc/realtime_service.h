// Internal to physics-proc's real-time service (realtime.h): the Service class, shared by
// realtime.cc (the loop: stepping, publishing, the link layer, the summary) and
// realtime_inputs.cc (what the service does with each input on its way in: the instructor's
// actions as inputs, the reports and journal of every applied input, backtracks, station and
// display faults, engine stalls).
#pragma once

#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "crane_msgs/lcmt_instructor_command.hpp"
#include "crane_msgs/lcmt_session_notice.hpp"
#include "crane_msgs/lcmt_world_state.hpp"
#include "physics-proc/crane_links.h"
#include "physics-proc/headless.h"
#include "physics-proc/realtime.h"
#include "physics-proc/world_messages.h"
#include "session/input_applier.h"
#include "transport/publisher.h"
#include "transport/subscriber.h"

namespace rig::physics_proc::realtime_internal {

// Steady clock, microseconds: the pacing clock of the service.
int64_t WallUs();

// The service: one per run. Handlers run on the loop's thread (inside SafeSubscriber).
class Service {
 public:
  Service(physics::Simulation* sim, const RealtimeOptions& options);
  nlohmann::json Run(const std::atomic<bool>* stop);

 private:
  Station StationOf(const transport::RosterMember& member) const;
  void OnCommand(const crane_msgs::lcmt_operator_command& cmd);
  void OnInstructor(const crane_msgs::lcmt_instructor_command& cmd);
  // The instructor's action as an input on the queue, for the next step.
  void PushInstructorInput(const crane_msgs::lcmt_instructor_command& cmd, const std::string& by);
  // Publishes an instructor action's outcome on instructor_events and keeps it to answer the
  // action's repeats (the console re-sends until it hears). `by` empty: physics-proc's own.
  void InstructorEvent(const std::string& by, int8_t severity, int crane, const std::string& text);
  // Every input on its way in: journal entry, reports, and what the service itself must follow.
  void OnApplied(const session::Input& input, const session::Outcome& outcome);
  void ReportFault(const session::Input& input, const session::Outcome& outcome, const std::string& tag);
  void ReportRigging(const session::Input& input, const session::Outcome& outcome);
  // Sim seconds per wall second (clamped to [0.01, 100]): the world-state period and the catch-up
  // bound follow, so the stations still see world_state_hz of wall time.
  void SetPace(double scale);
  // "faults: #0 wind site 12.0 m/s ... ON; #1 ... waiting from 40.0 s" on instructor_events,
  // whenever the set acting or waiting changes and every 2 s of wall time (for a late joiner).
  void PublishFaultStatus(int64_t now_us);
  void FollowTimeScale(const session::Input& input, const session::Outcome& outcome, const std::string& tag);
  void FollowBacktrack(const session::Input& input, const session::Outcome& outcome, const std::string& tag);
  // The active station fault of `kind` on `crane`, or nullptr.
  const physics::Fault* StationFault(physics::FaultKind kind, int crane) const;
  void ApplyDisplayFaults(crane_msgs::lcmt_world_state* ws);
  void OnNotice(const crane_msgs::lcmt_session_notice& notice);
  // Runs the steps that are due by the wall clock; false once the session is over.
  bool StepDue(int64_t now_us);
  // Each crane's drive (when changed) and rigging requests, from the link layer to the queue.
  void PushDrives();
  void FollowStalls();
  void ApplyDue();
  void CheckEStops(int64_t now_us);
  void CheckSetDown();
  void PublishWorld(int8_t run_state);
  void PublishEvents();
  // The live assessment: on instructor_events while the session runs, on everyone's events at
  // its end (`final`).
  void PublishAssessment(bool final);
  void PublishPeriodic(int64_t now_us);
  void Alarm(int8_t code, int8_t severity, int crane, const std::string& text);
  std::vector<crane_msgs::lcmt_alarm> ActiveAlarms() const;
  void AddClearanceAlarms(double time_s, std::vector<crane_msgs::lcmt_alarm>* out) const;
  nlohmann::json Summary(double wall_s) const;

  physics::Simulation* sim_;
  RealtimeOptions options_;
  std::string url_;
  lcm::LCM lcm_;
  transport::SafeSubscriber subscriber_;
  transport::Publisher publisher_;
  CraneLinks links_;
  session::InputQueue queue_;
  session::InputApplier applier_;
  std::vector<session::Input> pushed_drive_;  // per crane: the drive last pushed
  std::vector<bool> drive_pushed_;            // per crane: whether pushed_drive_ holds one
  std::vector<int64_t> drive_due_step_;       // per crane: the step the last pushed drive acts at
  std::vector<crane_msgs::lcmt_crane_state> frozen_reading_;  // per crane: LMI sensor fault
  std::vector<bool> reading_frozen_;
  std::vector<bool> stalled_;  // per crane: an engine stall acted at the last look
  std::map<int, LiftTracker> track_at_snapshot_;
  int64_t journal_index_ = 0, commands_dropped_by_fault_ = 0;
  uint64_t fault_acting_mask_ = ~0ull, fault_waiting_mask_ = ~0ull;  // per fault id (< 64)
  int64_t next_fault_status_us_ = 0;
  int64_t assess_every_ = 1;  // steps: 10 s of sim
  WorldIdentity identity_;
  std::vector<crane_msgs::lcmt_scene_description> scene_;
  LiftTracker track_;
  double dt_, scale_ = 1.0;
  int64_t world_every_ = 1, max_catch_up_ = 1;
  int64_t clock_origin_us_ = 0, steps_since_origin_ = 0;
  int64_t commands_ = 0, overruns_ = 0, world_states_ = 0, steps_at_last_rate_ = 0;
  int64_t next_scene_us_ = 0, next_heartbeat_us_ = 0, rate_window_us_ = 0, paused_published_us_ = 0;
  double rtf_ = 0.0, supported_since_s_ = -1.0;
  size_t events_published_ = 0;
  bool paused_ = false, finished_ = false, pace_changed_ = false;
  std::string paused_by_;  // what the stations show while paused
  std::string end_reason_;
  std::map<std::string, crane_msgs::lcmt_alarm> last_instructor_event_;  // per instructor (roster)
  std::map<std::string, int64_t> instructor_sequences_;  // per instructor: the last action's
  int64_t last_notice_sequence_ = -1;
  std::string recording_alarm_;  // active while the recording is known to have failed
  nlohmann::json e_stops_ = nlohmann::json::array();
  nlohmann::json notices_ = nlohmann::json::array();
  nlohmann::json refused_releases_ = nlohmann::json::array();
};

}  // namespace rig::physics_proc::realtime_internal
