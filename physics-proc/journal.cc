#include "physics-proc/journal.h"

#include <cmath>

namespace rig::physics_proc {

crane_msgs::lcmt_input ToJournal(const session::Input& in, const session::Outcome& outcome, const JournalStamp& stamp) {
  crane_msgs::lcmt_input m{};
  m.utime = std::llround(stamp.time_s * 1e6);
  m.journal_index = stamp.journal_index;
  m.boot_id = stamp.boot_id;
  m.step = in.step;
  m.epoch = stamp.epoch;
  m.kind = static_cast<int8_t>(in.kind);
  m.crane_index = static_cast<int8_t>(in.crane);
  m.origin = std::string(in.origin_id());
  m.sticks[0] = static_cast<float>(in.sticks.travel_forward);
  m.sticks[1] = static_cast<float>(in.sticks.slew_left);
  m.sticks[2] = static_cast<float>(in.sticks.boom_up);
  m.sticks[3] = static_cast<float>(in.sticks.hoist_up);
  m.held = in.held;
  m.e_stop = in.e_stop;
  m.argument = in.kind == session::InputKind::kFaultOn ? static_cast<int32_t>(in.fault.kind) : in.argument;
  for (int k = 0; k < 4; ++k) m.fault_values[k] = in.fault.values[static_cast<size_t>(k)];
  if (in.kind == session::InputKind::kTimeScale) m.fault_values[0] = in.value;
  m.fault_timing_s[0] = in.fault.start_s;
  m.fault_timing_s[1] = in.fault.duration_s;
  m.fault_timing_s[2] = in.fault.period_s;
  m.automatic = in.automatic;
  m.applied = outcome.applied;
  m.result = outcome.value;
  const bool labelled = in.kind == session::InputKind::kSnapshot && outcome.applied;
  m.text = labelled ? std::string(in.label_text()) : outcome.reason.substr(0, 200);
  return m;
}

bool FromJournal(const crane_msgs::lcmt_input& m, session::Input* in) {
  if (!session::IsInputKind(m.kind)) return false;
  *in = session::Input{};
  in->step = m.step;
  in->kind = static_cast<session::InputKind>(m.kind);
  in->crane = m.crane_index;
  in->set_origin(m.origin);
  // The sticks travel as float: the live service applies the same float-rounded values (see
  // realtime.cc), so a re-run from the journal sees exactly what the live run saw.
  in->sticks = {m.sticks[0], m.sticks[1], m.sticks[2], m.sticks[3]};
  in->held = m.held;
  in->e_stop = m.e_stop;
  in->argument = m.argument;
  in->automatic = m.automatic;
  if (in->kind == session::InputKind::kFaultOn) {
    in->fault.kind = static_cast<physics::FaultKind>(m.argument);
    in->fault.crane = m.crane_index;
    for (int k = 0; k < 4; ++k) in->fault.values[static_cast<size_t>(k)] = m.fault_values[k];
    in->fault.start_s = m.fault_timing_s[0];
    in->fault.duration_s = m.fault_timing_s[1];
    in->fault.period_s = m.fault_timing_s[2];
  }
  if (in->kind == session::InputKind::kTimeScale) in->value = m.fault_values[0];
  // A snapshot is repeated under the number it was given.
  if (in->kind == session::InputKind::kSnapshot) {
    in->argument = m.result;
    if (m.applied) in->set_label(m.text);
  }
  return true;
}

}  // namespace rig::physics_proc
