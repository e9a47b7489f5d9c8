// The input journal on the wire: one lcmt_input per input physics-proc applied, built here and
// read back here (re-simulation), so the two directions cannot drift apart.
#pragma once

#include <cstdint>

#include "crane_msgs/lcmt_input.hpp"
#include "session/input_applier.h"
#include "session/inputs.h"

namespace rig::physics_proc {

struct JournalStamp {
  int64_t journal_index = 0;
  int64_t boot_id = 0;
  int32_t epoch = 0;
  double time_s = 0.0;  // simulation time when applied
};

crane_msgs::lcmt_input ToJournal(const session::Input& input, const session::Outcome& outcome, const JournalStamp& stamp);

// The input a journal entry recorded (its step, kind, crane, values); false if the entry does
// not describe one (unknown kind).
bool FromJournal(const crane_msgs::lcmt_input& entry, session::Input* input);

}  // namespace rig::physics_proc
