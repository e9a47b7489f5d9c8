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
#include "physics/simulation.h"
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
};

// Runs until *stop becomes true, duration_s passes, the guard stops the simulation, the lift
// ends or a session notice stops the session. Returns the session summary (SessionSummary plus
// link, trust and transport counters, e-stops, notices). Throws std::runtime_error if LCM
// cannot be opened or the identity is missing.
nlohmann::json RunRealtime(physics::Simulation* sim, const RealtimeOptions& options, const std::atomic<bool>* stop);

}  // namespace rig::physics_proc
