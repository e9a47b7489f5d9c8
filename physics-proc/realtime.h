// physics-proc as the rig's real-time LCM service.
//
// Fixed physics step paced to the wall clock (optionally scaled by time_scale): each loop runs
// the steps that are due, then waits for LCM traffic until the next one. More than
// max_catch_up_steps behind counts an overrun and re-syncs the clock instead of racing to catch
// up. Publishes world_state at 60 Hz (sim time), the scene description (all chunks) at 1 Hz, a
// heartbeat at 2 Hz and one lcmt_alarm on "events" per new event, every message signed with the
// physics member's roster key. Consumes, verified against the session roster (no handler sees an
// unsigned or foreign message): operator_command through CraneLinks (ownership, e-stop from any
// operator, interlocks), instructor_command (e-stop, reset, pause, resume), session_notice
// (recording failures: alarm every station, then continue, pause or stop as the notice says).
//
// One way in: every input that changes the world (a crane's drive as the link layer decides it,
// rigging requests, the instructor's faults, snapshots, backtracks, pause and resume) is pushed
// to one session::InputQueue stamped with the step it takes effect and applied by
// session::InputApplier before that step; each applied input is published on input_journal with
// its step and outcome, so the log holds what a re-simulation needs. A drive is journalled when
// it changes. Station faults act here: a link-loss fault drops that station's commands, a
// latency fault stamps its drives latency_s later (a stop is never delayed: it cancels the
// drives still waiting), a stuck control holds one stick at a value while the crane is armed,
// an LMI sensor fault freezes or scales that crane's published load and % capacity (the LMI
// itself and the partner's figures stay true). A backtrack restores a snapshot bit-exactly, adds
// one to world_state's epoch, and leaves every crane not armed (the trainees re-arm at neutral).
//
// Interlocks applied here: a rigging release is refused while that crane's slings carry more
// than scenario.safety.release_max_load_share of the load's weight; an e-stop on one crane holds
// both while they share the load (scenario.safety.e_stop_holds_shared_load); the time from an
// e-stop's arrival to its crane's joint rates reaching zero is measured and published.
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "physics-proc/crane_links.h"
#include "assessment/tailing_curve.h"
#include "assessment/weights.h"
#include "physics/simulation.h"
#include "session/snapshots.h"
#include "transport/publisher.h"

namespace rig::physics_proc {

struct RealtimeOptions {
  std::string lcm_url;                 // empty: the roster's URL
  transport::SessionIdentity identity;  // the session roster and physics' own key (required)
  double time_scale = 1.0;             // sim seconds per wall second (> 1 for fast drills and tests)
  double world_state_hz = 60.0;        // wall-clock rate
  double scene_hz = 1.0;
  double heartbeat_hz = 2.0;
  double duration_s = 0.0;             // wall seconds to run; 0 = until stopped
  double end_after_set_down_s = -1.0;  // >= 0: stop once the load has stood on supports this long
  int max_catch_up_steps = 200;
  LinkSettings links;
  session::SnapshotSettings snapshots;  // the instructor's marks and the automatic ring
  const assessment::TailingCurve* tailing_curve = nullptr;  // the planned curve (borrowed), or none
  assessment::Weights weights;          // of the live assessment (instructor_events every 10 s of
                                        // sim, everyone's events at the end, the summary)
};

// Runs until *stop becomes true, duration_s passes, the guard stops the simulation, the lift
// ends or a session notice stops the session. Returns the session summary (SessionSummary plus
// link, trust and transport counters, e-stops, notices). Throws std::runtime_error if LCM
// cannot be opened or the identity is missing.
nlohmann::json RunRealtime(physics::Simulation* sim, const RealtimeOptions& options, const std::atomic<bool>* stop);

}  // namespace rig::physics_proc
