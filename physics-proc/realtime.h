// physics-proc as the rig's real-time LCM service.
//
// Fixed physics step paced to the wall clock (optionally scaled by time_scale): each loop runs the steps that are due, then waits
// for LCM traffic until the next one. More than max_catch_up_steps behind counts an overrun and
// re-syncs the clock instead of racing to catch up. Publishes world_state at 60 Hz (sim time),
// the scene description (all chunks) at 1 Hz, a heartbeat at 2 Hz and one lcmt_alarm on
// "events" per new event. Consumes operator_command through CraneLinks.
#pragma once

#include <atomic>
#include <string>

#include <nlohmann/json.hpp>

#include "physics-proc/crane_links.h"
#include "physics/simulation.h"

namespace rig::physics_proc {

struct RealtimeOptions {
  std::string lcm_url;                 // empty: transport::ResolveLcmUrl default
  std::string station_id = "physics";  // heartbeat station name
  double time_scale = 1.0;             // sim seconds per wall second (> 1 for fast drills and tests)
  double world_state_hz = 60.0;        // wall-clock rate
  double scene_hz = 1.0;
  double heartbeat_hz = 2.0;
  double duration_s = 0.0;             // wall seconds to run; 0 = until stopped
  double end_after_set_down_s = -1.0;  // >= 0: stop once the load has stood on supports this long
  int max_catch_up_steps = 200;
  LinkSettings links;
};

// Runs until *stop becomes true, duration_s passes, or the guard stops the simulation.
// Returns the session summary (SessionSummary plus link and transport counters).
nlohmann::json RunRealtime(physics::Simulation* sim, const RealtimeOptions& options, const std::atomic<bool>* stop);

}  // namespace rig::physics_proc
