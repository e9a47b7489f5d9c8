// The operator console's loop: LCM in (SafeSubscriber only), the operator's or the script's
// sticks out.
//
// Threads: the loop thread (the caller of Run) receives, runs the plan, polls and draws the front
// end (a frame is drawn on one turn and shown by FrontEnd::Present on a later one, once the GL
// has finished it: the keys are read meanwhile) and publishes heartbeats; between those it waits
// inside SafeSubscriber::HandleFor (at most 20 ms, 4 ms with a window: input_poll_s), so
// handlers run on it. A command thread publishes
// lcmt_operator_command on "operator_command" every 20 ms (50 Hz, wall time) from the latest
// input the loop handed over, so that a slow frame (software GL draws a frame in tens of ms)
// does not slow the command rate, and at once on every change of a button (dead-man, e-stop,
// tie, release) and on a stick leaving or returning to neutral or moving by a fifth of its
// travel (at most once per stick_send_gap_s).
// If the loop has not handed over fresh input for input_stale_s, the command thread sends
// neutral sticks with the dead-man released: a frozen UI must not keep a crane moving. Each such
// stall is counted and printed (with its wall time) when it begins and when the loop is back.
// Heartbeats (lcmt_heartbeat on "heartbeat") every 0.5 s (2 Hz); front-end frames at 15 Hz (--max-fps).
//
// Scripted trainee (plan and scenario given): the whole plan runs in a physics::PlanRunner on a
// ConsolePlanWorld, one runner.Update per received world state, so conditions on the partner
// crane are judged from the shared world state; only the own crane's sticks are published, with
// the dead-man held. When the plan ends the console sends neutral sticks for 1 s and returns 0;
// when it fails, the same and 4 with the failure text.
//
// Replay mode (options.replay: fed by rig-replay on its own URL): the console only listens. No
// command thread, no heartbeat, no closing command, no publisher at all (nothing can be sent);
// the front end's keys are read only for the window's own use (help, close). Packets are
// verified with ReplayListenerSettings() against the identity's roster when there is one (a
// signature counter that goes back is the player's seek: SafeSubscriberOptions::replay_listener),
// the model runs in replay mode (console_model.h: a jump back or far ahead is a seek, and is
// printed "replay moved to sim T s"), and a headless replay console runs until --duration-s or a
// signal (a finished session may be sought back). The summary says "replay": true and the range
// of sim times seen.
//
// Parameters: ConsoleAppSettings (defaults below). Call Run from one thread; `stop` may be set
// from a signal handler.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "console/command_builder.h"
#include "console/console_model.h"
#include "console/console_plan_world.h"
#include "console/operator_controls.h"
#include "console/options.h"
#include "physics/plan.h"
#include "physics/scenario.h"
#include "transport/publisher.h"
#include "transport/subscriber.h"

namespace rig::console {

// Exit codes of operator-console (also in UsageText()).
enum ExitCode : int {
  kExitOk = 0,
  kExitBadFile = 1,
  kExitBadArguments = 2,
  kExitCannotStart = 3,  // LCM or the window could not be opened
  kExitPlanFailed = 4,
  kExitPlanUnfinished = 5,  // duration elapsed, window closed or signal before the plan ended
  kExitPlanInterrupted = 6,  // physics restarted or backtracked under a running plan
};

struct ConsoleAppSettings {
  double command_period_s = 0.02;    // 50 Hz operator commands
  double heartbeat_period_s = 0.5;   // 2 Hz heartbeats
  double frame_period_s = 1.0 / 15;  // front-end frames (operator-console --max-fps, 15)
  double link_timeout_s = 1.0;       // no world state this long: physics link lost
  double end_neutral_s = 1.0;        // neutral sticks after the plan ends, before exiting
  // Loop silent this long: the command thread sends neutral (and, for a human, the sticks must
  // come back to neutral before they drive again). As long as physics' command watchdog (0.5 s):
  // a window that the display server starves for a moment is no reason to stop a crane sooner
  // than a lost link would.
  double input_stale_s = 0.5;
  // A stick that leaves or returns to neutral, or moves by a fifth of full deflection, is sent at
  // once (between the 50 Hz ticks), at most once per this interval: a key press reaches physics
  // without waiting up to a whole tick, and an analog stick sweeping cannot flood the link.
  double stick_send_gap_s = 0.008;
  // With a window, the loop looks at the keyboard and the pads at least this often (it also
  // wakes on every packet): a key pressed just after a world state waits at most this long.
  double input_poll_s = 0.004;
};

struct PlanStatus {
  std::string name;
  size_t steps = 0;
  size_t next_step = 0;
  bool finished = false;  // ended (end step or end_time_s)
  bool failed = false;
  std::string failure;
  const std::vector<std::string>* log = nullptr;
};

// Everything a front end draws in one frame; references are valid during Draw only.
struct FrameView {
  const ConsoleModel& model;
  const crane_msgs::lcmt_operator_command& last_command;
  const StickInput& input;
  const std::vector<Banner>& banners;
  const PlanStatus* plan;  // null without a script
  int64_t now_us;          // monotonic clock of the model
  double command_rate_hz;  // measured over the last heartbeat period
  int64_t rejected_packets;
  bool claimed;               // this console asks for its crane
  double reset_progress;      // 0..1 while the e-stop reset key is held
  const physics::Scenario* scenario;  // axis limits for rates and stopping distances; may be null
  const ConsoleSite& site;            // the foundation, the load's size, the steel (from the scenario)
};

// The windowed UI (or a test double). Called on the loop's thread.
class FrontEnd {
 public:
  virtual ~FrontEnd() = default;
  // Reads the keyboard and the gamepad into *raw (levels; the loop turns them into latches and
  // requests). False once the operator has confirmed closing the console.
  virtual bool Poll(RawControls* raw) = 0;
  // Draws a frame and sets the GL on it; Present shows it once the GL has finished it.
  virtual void Draw(const FrameView& view) = 0;
  // Shows the frame Draw left as soon as it is finished; true when no frame waits any more. The
  // loop polls the keys between Draw and Present, so that a key is not held up for the time
  // software GL takes to rasterise the frame. Without a GL (test doubles) nothing waits.
  virtual bool Present() { return true; }
};

struct RunResult {
  int exit_code = kExitOk;
  std::string reason;      // "plan finished", "plan failed: ...", "duration", ...
  nlohmann::json summary;  // see ConsoleApp::Summary
};

class ConsoleApp {
 public:
  // Borrows everything; all must outlive the app. lcm must be good(). front_end may be null
  // (headless). plan null or set (scripted trainee, which needs the scenario); the scenario may
  // also come alone (axis limits for the rates panel).
  // identity: the session roster and this station's key; every message is then signed and only
  // verified messages are read. Null only for in-process tests (plain messages on memq://).
  // Replay mode (options.replay): only identity->roster is used, to verify (the key is not); a
  // null identity or roster reads plain or unverified messages.
  ConsoleApp(const ConsoleOptions& options, lcm::LCM* lcm, FrontEnd* front_end, const physics::Scenario* scenario,
             const physics::Plan* plan, ConsoleAppSettings settings = ConsoleAppSettings(),
             const transport::SessionIdentity* identity = nullptr);
  ~ConsoleApp();

  // Runs until the plan ends, the duration elapses, the session ends (headless without a
  // script), the window closes or *stop becomes true.
  RunResult Run(const std::atomic<bool>* stop);

  // Called once per loop iteration with the monotonic time (tests drive fake physics with it).
  std::function<void(int64_t now_us)> on_loop;

  const ConsoleModel& model() const { return model_; }
  const transport::SafeSubscriber& subscriber() const { return *subscriber_; }

 private:
  // What the loop hands to the command thread (guarded by mutex_).
  struct Shared {
    StickInput input;          // sticks, dead-man, e-stop; tie / release: pending requests
    bool link_ok = false;      // physics link up
    bool neutral = false;      // the plan is over: neutral sticks until exit
    int64_t refreshed_us = 0;  // when the loop last handed input over (monotonic)
    bool send_now = false;     // a button or a stick changed: send before the next 20 ms tick
    int64_t stick_sent_us = 0;  // when a stick change last asked for an early message
    crane::OperatorCommand sent_sticks;  // the sticks of that message
    crane_msgs::lcmt_operator_command last_command{};
    int64_t commands_in_window = 0;  // since the last heartbeat
    bool stalled = false;            // the command thread is sending neutral for a silent loop
  };

  void OnWorldState(const crane_msgs::lcmt_world_state& world);
  // Acts on a new epoch: a human's claim is dropped, a plan is interrupted.
  void OnEpochChange(const std::string& reason);
  // Hands the loop's current input, link state and plan sticks to the command thread.
  void Refresh(int64_t now_us, bool neutral);
  void CommandThread();
  void ReportStall(bool stalled, int64_t silent_us);  // under mutex_, from the command thread
  std::atomic<int64_t> window_stalls_{0};             // silent-loop spells (neutral sent)
  void PublishHeartbeat(int64_t now_us);
  PlanStatus CurrentPlanStatus() const;
  nlohmann::json Summary(const RunResult& result, double wall_s) const;

  ConsoleOptions options_;
  lcm::LCM* lcm_;
  FrontEnd* front_end_;
  const physics::Scenario* scenario_;
  ConsoleSite site_;  // from scenario_, made once
  const physics::Plan* plan_;
  ConsoleAppSettings settings_;
  ConsoleModel model_;
  std::unique_ptr<transport::SafeSubscriber> subscriber_;
  std::unique_ptr<transport::Publisher> publisher_;  // null in replay mode: nothing is sent
  std::string interrupted_;   // why the plan was interrupted; empty while it is not
  int64_t e_stop_pressed_us_ = -1;  // when the console's e-stop latched (for "not accepted")
  std::unique_ptr<ConsolePlanWorld> plan_world_;
  std::unique_ptr<physics::PlanRunner> runner_;
  bool plan_done_ = false;
  StickInput input_;          // the front end's, loop thread only
  OperatorControls controls_;  // loop thread only

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool thread_stop_ = false;  // guarded by mutex_
  Shared shared_;             // guarded by mutex_
  CommandBuilder builder_;    // guarded by mutex_ while the command thread runs
  std::thread command_thread_;

  int64_t heartbeats_sent_ = 0;
  std::atomic<int64_t> publish_failures_{0};
  double command_rate_hz_ = 0.0;
  int64_t rate_window_start_us_ = 0;
};

// Writes `summary` to `path` (2-space JSON), every number rounded to the precision its key's unit
// calls for (assessment/summary_precision.h). False with *error on failure.
bool WriteSummary(const std::string& path, const nlohmann::json& summary, std::string* error);

}  // namespace rig::console
