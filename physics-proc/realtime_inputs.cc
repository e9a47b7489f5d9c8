// What the real-time service does with each input on its way in (realtime_service.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <string>

#include "physics-proc/journal.h"
#include "physics-proc/realtime_service.h"
#include "transport/channels.h"

namespace rig::physics_proc::realtime_internal {

// An instructor action as an input, stamped for the next step: faults go to the simulation's
// fault list (they act in the physics, are part of a snapshot and of the state hash) and are
// reported on instructor_events only: the trainees see the symptoms.
void Service::PushInstructorInput(const crane_msgs::lcmt_instructor_command& cmd, const std::string& by) {
  session::Input in;
  in.step = sim_->step_count();
  in.crane = cmd.crane_index;
  in.request = cmd.sequence;
  in.set_origin(by);
  switch (cmd.action) {
    case 3: in.kind = session::InputKind::kPause; break;
    case 4: in.kind = session::InputKind::kResume; break;
    case 5:
      in.kind = session::InputKind::kSnapshot;
      in.set_label(cmd.text);
      break;
    case 6:
      in.kind = session::InputKind::kBacktrack;
      in.argument = cmd.argument;
      break;
    case 9:
      in.kind = session::InputKind::kTimeScale;
      in.value = cmd.values[0];
      break;
    case 7:
      in.kind = session::InputKind::kFaultOn;
      if (!physics::IsFaultKind(cmd.argument)) {
        InstructorEvent(by, 2, cmd.crane_index, "[seq " + std::to_string(cmd.sequence) +
                                                    "] fault refused: unknown fault kind " + std::to_string(cmd.argument));
        return;
      }
      in.fault.kind = static_cast<physics::FaultKind>(cmd.argument);
      in.fault.crane = cmd.crane_index;
      in.fault.start_s = sim_->time_s() + cmd.timing_s[0];
      in.fault.duration_s = cmd.timing_s[1];
      in.fault.period_s = cmd.timing_s[2];
      for (int i = 0; i < 4; ++i) in.fault.values[static_cast<size_t>(i)] = cmd.values[i];
      break;
    default:
      in.kind = session::InputKind::kFaultOff;
      in.argument = cmd.argument;
      break;
  }
  if (!queue_.Push(in)) InstructorEvent(by, 2, cmd.crane_index, "[seq " + std::to_string(cmd.sequence) + "] refused: input queue full");
}

void Service::OnApplied(const session::Input& in, const session::Outcome& outcome) {
  JournalStamp stamp{journal_index_++, identity_.boot_id, identity_.epoch, static_cast<double>(in.step) * dt_};
  publisher_.Publish(transport::kInputJournalChannel, ToJournal(in, outcome, stamp));
  const std::string by(in.origin_id());
  const std::string tag = in.request != 0 ? "[seq " + std::to_string(in.request) + "] " : "";
  char text[200];
  switch (in.kind) {
    case session::InputKind::kDrive:
      return;
    case session::InputKind::kTie:
    case session::InputKind::kRelease:
      ReportRigging(in, outcome);
      return;
    case session::InputKind::kFaultOn:
    case session::InputKind::kFaultOff:
      ReportFault(in, outcome, tag);
      return;
    case session::InputKind::kSnapshot:
      if (!outcome.applied) {
        InstructorEvent(by, 2, -1, tag + "snapshot refused: " + outcome.reason);
        return;
      }
      track_at_snapshot_[outcome.value] = track_;
      for (auto it = track_at_snapshot_.begin(); it != track_at_snapshot_.end();) {
        it = applier_.snapshots().Find(it->first) == nullptr ? track_at_snapshot_.erase(it) : std::next(it);
      }
      std::snprintf(text, sizeof text, "snapshot %d kept at sim %.3f s (step %lld)%s%s", outcome.value, sim_->time_s(),
                    static_cast<long long>(sim_->step_count()), in.automatic ? ", automatic" : ", by ",
                    in.automatic ? "" : (by + (in.label_text().empty() ? "" : ": " + std::string(in.label_text()))).c_str());
      InstructorEvent(by, 1, -1, tag + text);
      return;
    case session::InputKind::kBacktrack:
      FollowBacktrack(in, outcome, tag);
      return;
    case session::InputKind::kPause:
    case session::InputKind::kResume:
      paused_ = in.kind == session::InputKind::kPause;
      paused_by_ = "paused by the instructor (" + by + ")";
      Alarm(kAlarmSession, 1, -1, paused_ ? "session paused by the instructor" : "session resumed by the instructor");
      return;
    case session::InputKind::kTimeScale:
      FollowTimeScale(in, outcome, tag);
      return;
  }
}

void Service::SetPace(double scale) {
  scale_ = std::clamp(scale, 0.01, 100.0);
  world_every_ = std::max<int64_t>(1, std::llround(scale_ / (options_.world_state_hz * dt_)));
  max_catch_up_ = static_cast<int64_t>(options_.max_catch_up_steps * std::max(1.0, scale_));
}

// The instructor's time scale: the clock restarts from now at the new pace (no step is taken or
// skipped by the change itself).
void Service::FollowTimeScale(const session::Input& in, const session::Outcome& outcome, const std::string& tag) {
  const std::string by(in.origin_id());
  if (!outcome.applied) {
    InstructorEvent(by, 2, -1, tag + "time scale refused: " + outcome.reason);
    return;
  }
  SetPace(in.value);
  clock_origin_us_ = WallUs();
  steps_since_origin_ = 0;
  pace_changed_ = true;
  char text[120];
  std::snprintf(text, sizeof text, "time scale %.2fx (sim s per wall s) set by the instructor (%s)", scale_, by.c_str());
  Alarm(kAlarmSession, 0, -1, text);
  InstructorEvent(by, 1, -1, tag + text);
}

void Service::PublishFaultStatus(int64_t now_us) {
  const std::vector<physics::Fault>& faults = sim_->faults();
  const double t = sim_->time_s();
  uint64_t acting = 0, waiting = 0;
  for (size_t i = 0; i < faults.size() && i < 64; ++i) {
    if (faults[i].ActiveAt(t)) acting |= uint64_t{1} << i;
    else if (faults[i].cleared_at_s < 0.0 && t < faults[i].start_s) waiting |= uint64_t{1} << i;
  }
  if (acting == fault_acting_mask_ && waiting == fault_waiting_mask_ && now_us < next_fault_status_us_) return;
  fault_acting_mask_ = acting;
  fault_waiting_mask_ = waiting;
  next_fault_status_us_ = now_us + 2000000;
  std::string text = "faults:";
  int shown = 0, hidden = 0;
  for (size_t i = 0; i < faults.size() && i < 64; ++i) {
    const bool on = ((acting >> i) & 1u) != 0, wait = ((waiting >> i) & 1u) != 0;
    if (!on && !wait) continue;
    const physics::Fault& f = faults[i];
    const std::string values = physics::DescribeFaultValues(f);
    char state[64];
    if (wait) std::snprintf(state, sizeof state, "waiting from %.1f s", f.start_s);
    else if (f.duration_s > 0.0) std::snprintf(state, sizeof state, "ON until %.1f s", f.start_s + f.duration_s);
    else std::snprintf(state, sizeof state, "ON");
    char item[200];
    std::snprintf(item, sizeof item, "%s #%zu %s %s%s%s %s", shown > 0 ? ";" : "", i, physics::FaultKindName(f.kind),
                  f.crane < 0 ? "site" : sim_->scenario().cranes[static_cast<size_t>(f.crane)].crane.name.c_str(),
                  values.empty() ? "" : ", ", values.c_str(), state);
    if (text.size() + std::strlen(item) > 185) {
      ++hidden;
      continue;
    }
    text += item;
    ++shown;
  }
  if (shown + hidden == 0) text += " none acting or waiting";
  if (hidden > 0) text += " (+" + std::to_string(hidden) + " more)";
  publisher_.Publish(transport::kInstructorEventsChannel, MakeAlarm(t, kAlarmInstructor, 0, -1, text));
}

void Service::ReportRigging(const session::Input& in, const session::Outcome& outcome) {
  const int c = in.crane;
  if (in.kind == session::InputKind::kTie) {
    if (!outcome.applied) Alarm(kAlarmRigging, 1, c, "tie refused: slings do not reach");
    return;
  }
  if (outcome.applied) {
    Alarm(kAlarmRigging, 0, c, sim_->scenario().cranes[c].crane.name + " rigging released");
    return;
  }
  const double share = sim_->SlingShareOfLoad(c);
  char text[160];
  std::snprintf(text, sizeof text, "release refused: %s slings carry %.0f %% of the load (limit %.0f %%)",
                sim_->scenario().cranes[c].crane.name.c_str(), 100.0 * share,
                100.0 * sim_->scenario().safety.release_max_load_share);
  Alarm(kAlarmRigging, 2, c, text);
  refused_releases_.push_back({{"crane", c}, {"sim_time_s", sim_->time_s()}, {"share", share}});
}

void Service::ReportFault(const session::Input& in, const session::Outcome& outcome, const std::string& tag) {
  const std::string by(in.origin_id());
  if (in.kind == session::InputKind::kFaultOff) {
    if (!outcome.applied) {
      InstructorEvent(by, 2, in.crane, tag + "fault-off refused: " + outcome.reason);
      return;
    }
    InstructorEvent(by, 1, in.crane,
                    tag + "faults off: " + std::to_string(outcome.value) + " " +
                        physics::FaultKindName(static_cast<physics::FaultKind>(in.argument)) + " by " + by);
    return;
  }
  if (!outcome.applied) {
    InstructorEvent(by, 2, in.fault.crane, tag + "fault refused: " + outcome.reason);
    return;
  }
  const physics::Fault& f = in.fault;
  char when[96];
  if (f.duration_s > 0) {
    std::snprintf(when, sizeof when, "from sim %.3f s for %.1f s", f.start_s, f.duration_s);
  } else {
    std::snprintf(when, sizeof when, "from sim %.3f s until fault-off", f.start_s);
  }
  InstructorEvent(by, 1, f.crane,
                  tag + "fault " + std::to_string(outcome.value) + " on: " + physics::FaultKindName(f.kind) + ", crane " +
                      std::to_string(f.crane) + ", " + when + ", by " + by);
}

// After a backtrack the service follows the restored state: a new epoch for every station, the
// drives journalled afresh, the cranes not armed, the lift figures of the snapshot's time.
void Service::FollowBacktrack(const session::Input& in, const session::Outcome& outcome, const std::string& tag) {
  const std::string by(in.origin_id());
  if (!outcome.applied) {
    InstructorEvent(by, 2, -1, tag + "backtrack refused: " + outcome.reason);
    return;
  }
  ++identity_.epoch;
  steps_at_last_rate_ = sim_->step_count();  // the real-time factor counts from the restored step
  std::fill(drive_pushed_.begin(), drive_pushed_.end(), false);
  std::fill(drive_due_step_.begin(), drive_due_step_.end(), sim_->step_count());
  std::fill(reading_frozen_.begin(), reading_frozen_.end(), false);
  auto it = track_at_snapshot_.find(outcome.value);
  if (it != track_at_snapshot_.end()) track_ = it->second;
  events_published_ = std::min(events_published_, sim_->events().size());
  supported_since_s_ = -1.0;
  char text[160];
  std::snprintf(text, sizeof text, "session backtracked to snapshot %d (sim %.3f s) by %s: epoch %d", outcome.value,
                sim_->time_s(), by.c_str(), identity_.epoch);
  links_.DisarmAll(sim_->time_s(), "the session was backtracked");
  Alarm(kAlarmSession, 1, -1, text);
  InstructorEvent(by, 1, -1, tag + text);
}

const physics::Fault* Service::StationFault(physics::FaultKind kind, int crane) const {
  for (const physics::Fault& f : sim_->faults()) {
    if (f.kind == kind && f.crane == crane && f.ActiveAt(sim_->time_s())) return &f;
  }
  return nullptr;
}

// An engine stall (a physics fault: the simulation stops every motion) keeps the crane not armed
// while it lasts, so that it restarts only once its trainee brings the controls to neutral.
void Service::FollowStalls() {
  for (int c = 0; c < sim_->crane_count(); ++c) {
    const bool stalled = StationFault(physics::FaultKind::kEngineStall, c) != nullptr;
    const std::string& name = sim_->scenario().cranes[c].crane.name;
    if (stalled && !stalled_[static_cast<size_t>(c)]) {
      links_.SetPowered(c, false, "engine stalled");
      Alarm(kAlarmControl, 2, c, name + " engine stalled: every motion stopped");
    } else if (!stalled && stalled_[static_cast<size_t>(c)]) {
      links_.SetPowered(c, true, "");
      Alarm(kAlarmControl, 1, c, name + " engine can be restarted: controls to neutral with the dead-man held");
    }
    stalled_[static_cast<size_t>(c)] = stalled;
  }
}

// The LMI sensor fault is a display fault by nature: the station's load and % capacity read
// frozen (at the values of the first world state under the fault) or scaled; the LMI's own
// judgement (state, blocked motions) and the partner crane's figures stay true.
void Service::ApplyDisplayFaults(crane_msgs::lcmt_world_state* ws) {
  for (size_t c = 0; c < ws->cranes.size(); ++c) {
    crane_msgs::lcmt_crane_state& cs = ws->cranes[c];
    const physics::Fault* f = StationFault(physics::FaultKind::kLmiSensor, static_cast<int>(c));
    if (f == nullptr) {
      reading_frozen_[c] = false;
      continue;
    }
    if (f->values[0] == 0.0) {
      if (!reading_frozen_[c]) frozen_reading_[c] = cs;
      reading_frozen_[c] = true;
      cs.hook_load_n = frozen_reading_[c].hook_load_n;
      cs.capacity_pct = frozen_reading_[c].capacity_pct;
      cs.dynamic_capacity_pct = frozen_reading_[c].dynamic_capacity_pct;
    } else {
      cs.hook_load_n *= f->values[1];
      cs.capacity_pct *= f->values[1];
      cs.dynamic_capacity_pct *= f->values[1];
    }
  }
}

}  // namespace rig::physics_proc::realtime_internal
