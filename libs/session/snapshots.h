// Snapshots of a session: the simulation's whole state (rigging, rope lengths, faults, LMI
// memory, statistics) kept by number so that the session can return to one (a backtrack).
//
// Two bounded rings: the instructor's marks (manual) and the automatic ones taken every
// auto_every_s of simulated time; when a ring is full its oldest snapshot goes. Numbers count up
// from 1 over the session and are never reused, so "backtrack 3" means one state or none.
// Besides the rings, the state at the session's start is kept as number 0 (the instructor's
// "restart": backtrack 0); it is never dropped.
// Slots are allocated at construction and states copied into them (SimState's vectors keep their
// capacity), so taking a snapshot allocates only the first time a slot is filled. Not thread-safe.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "physics/simulation.h"

namespace rig::session {

inline constexpr int kMaxSnapshotNumber = 1000000000;

struct SnapshotSettings {
  int manual_slots = 16;       // the instructor's marks kept
  int automatic_slots = 12;    // automatic snapshots kept (12 x 10 s: the last two minutes)
  double auto_every_s = 10.0;  // automatic snapshots at every whole multiple of this sim time; 0 = none
};

struct Snapshot {
  int number = 0;  // 0 = empty slot
  bool automatic = false;
  int64_t step = 0;
  double time_s = 0.0;
  std::string label;  // the instructor's text ("before the slew"), or "automatic"
  physics::SimState state;
};

class SnapshotRing {
 public:
  explicit SnapshotRing(SnapshotSettings settings);

  // Keeps the simulation's state now; `number` > 0 asks for that number (a re-simulation
  // repeating the journal), 0 takes the next one. Returns the number, or 0 if `number` is not
  // above every number used so far.
  int Take(const physics::Simulation& sim, bool automatic, const std::string& label, int number = 0);
  // Whether an automatic snapshot is due after the step that brought the simulation to time_s.
  bool AutomaticDue(double time_s) const;
  // After a backtrack to time_s: the next automatic snapshot is the next whole period after it.
  void RestartClock(double time_s);
  // Keeps the simulation's state now as snapshot 0, the session's start (InputApplier does it
  // at construction).
  void KeepStart(const physics::Simulation& sim);
  // Forgets the snapshots numbered above `number` (after a backtrack to it: they belong to the
  // abandoned timeline, and "the latest" must be one of the timeline now running).
  void DropAfter(int number);
  // The snapshot with this number (-1: the latest of either ring; 0: the session's start), or
  // nullptr if it is not kept.
  const Snapshot* Find(int number) const;
  // Every kept snapshot, oldest number first.
  std::vector<const Snapshot*> List() const;
  const SnapshotSettings& settings() const { return settings_; }
  int last_number() const { return last_number_; }

 private:
  SnapshotSettings settings_;
  std::vector<Snapshot> manual_, automatic_;
  Snapshot start_;
  bool has_start_ = false;
  size_t next_manual_ = 0, next_automatic_ = 0;
  int last_number_ = 0;
  double next_auto_s_ = 0.0;
};

}  // namespace rig::session
