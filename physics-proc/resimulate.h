// Exact re-simulation of a recorded session: the scenario rebuilt, the input journal applied step
// by step through the same queue and applier as the live service, headless, and every recorded
// world state compared with the re-run's at the same epoch and step.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "physics/simulation.h"

namespace rig::physics_proc {

struct ResimulateOptions {
  std::string log_path;     // an lcm-logger file of the session
  std::string roster_path;  // the session's roster: every journal entry and world state must verify
  bool progress = false;    // a progress line on stderr
  // >= 0: stop at this sim time, the first time the session reached it (the journal's inputs
  // before it applied, every recorded world state up to it compared): the start of a what-if
  // continuation with another plan (physics-proc --resimulate ... --from T --plan P).
  double from_s = -1.0;
};

// Returns {"identical": bool, "compared_world_states", "inputs_applied", "sim_time_s",
// "state_hash", "first_divergence": {...} or null, "log_problems": [...]}. The first divergence
// names the sim time, step, epoch and the body (or input) and by how much (m). Throws
// std::runtime_error when the log cannot be read at all or holds no journal.
nlohmann::json Resimulate(physics::Simulation* sim, const ResimulateOptions& options);

// What a session folder's session.json (tools/rig_launcher.py) says about `log_or_folder`: the
// log path, and the scenario and roster unless given (non-empty *scenario / *roster are kept).
// A scenario taken from session.json must still have the recorded SHA-256. Throws
// std::runtime_error naming the file and what is missing or changed.
void ResolveSession(const std::string& log_or_folder, std::string* log, std::string* scenario, std::string* roster);

}  // namespace rig::physics_proc
