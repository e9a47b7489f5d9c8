// Applies the session's inputs to a simulation: the one place an input changes the world.
//
// The live service, the re-simulation of a recorded session and the tests all call ApplyDue
// before each step; what it applied (and how it went) is handed to a callback, which is where
// physics-proc writes the input journal and its reports. A backtrack restores a snapshot
// bit-exactly and empties the queue (what waited belonged to the abandoned timeline).
// Not thread-safe; the simulation and queue must outlive the applier.
#pragma once

#include <cstdint>
#include <string>

#include "physics/simulation.h"
#include "session/inputs.h"
#include "session/snapshots.h"

namespace rig::session {

struct Outcome {
  bool applied = true;  // false: refused (release while loaded, tie out of reach, bad fault, ...)
  int32_t value = 0;    // fault on: its id; fault off: faults cleared; snapshot / backtrack: its number
  std::string reason;   // why it was refused (empty when applied)
};

class InputApplier {
 public:
  InputApplier(physics::Simulation* sim, InputQueue* queue, SnapshotSettings snapshots);

  // Applies, in push order, every queued input due at the simulation's current step, calling
  // on_applied(const Input&, const Outcome&) after each. Returns how many were applied.
  template <typename OnApplied>
  int ApplyDue(OnApplied&& on_applied) {
    int n = 0;
    Input input;
    while (queue_->PopDue(sim_->step_count(), &input)) {
      const Outcome outcome = Apply(input);
      on_applied(input, outcome);
      ++n;
    }
    return n;
  }
  Outcome Apply(const Input& input);
  // An automatic snapshot input, when one is due now (the caller pushes it, so that it travels
  // the same way as every other input); false if none is due.
  bool AutomaticSnapshotDue(Input* out) const;

  const SnapshotRing& snapshots() const { return snapshots_; }
  int backtracks() const { return backtracks_; }

 private:
  Outcome ApplyFaultOn(const Input& input);
  Outcome ApplyFaultOff(const Input& input);
  Outcome ApplyBacktrack(const Input& input);

  physics::Simulation* sim_;
  InputQueue* queue_;
  SnapshotRing snapshots_;
  int backtracks_ = 0;
};

}  // namespace rig::session
