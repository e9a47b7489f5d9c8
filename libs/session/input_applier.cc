#include "session/input_applier.h"

#include <stdexcept>

namespace rig::session {
namespace {

Outcome Refused(std::string why) {
  Outcome o;
  o.applied = false;
  o.reason = std::move(why);
  return o;
}

}  // namespace

InputApplier::InputApplier(physics::Simulation* sim, InputQueue* queue, SnapshotSettings snapshots)
    : sim_(sim), queue_(queue), snapshots_(snapshots) {
  snapshots_.KeepStart(*sim_);  // "restart": backtrack 0
}

Outcome InputApplier::Apply(const Input& input) {
  const bool crane_ok = input.crane >= 0 && input.crane < sim_->crane_count();
  switch (input.kind) {
    case InputKind::kDrive:
      if (!crane_ok) return Refused("no crane " + std::to_string(input.crane));
      sim_->SetEStop(input.crane, input.e_stop);
      sim_->SetHeld(input.crane, input.held);
      sim_->SetCommand(input.crane, input.sticks);
      return {};
    case InputKind::kTie:
      if (!crane_ok) return Refused("no crane " + std::to_string(input.crane));
      return sim_->Tie(input.crane) ? Outcome{} : Refused("slings do not reach their lugs");
    case InputKind::kRelease:
      if (!crane_ok) return Refused("no crane " + std::to_string(input.crane));
      return sim_->Release(input.crane) ? Outcome{} : Refused("its slings still carry the load");
    case InputKind::kFaultOn:
      return ApplyFaultOn(input);
    case InputKind::kFaultOff:
      return ApplyFaultOff(input);
    case InputKind::kSnapshot: {
      const int number = snapshots_.Take(*sim_, input.automatic, input.automatic ? "automatic" : std::string(input.label_text()),
                                         input.argument);
      if (number == 0) return Refused("snapshot number " + std::to_string(input.argument) + " already used");
      Outcome o;
      o.value = number;
      return o;
    }
    case InputKind::kBacktrack:
      return ApplyBacktrack(input);
    case InputKind::kPause:
    case InputKind::kResume:
      return {};  // pacing only: the caller stops or restarts the clock
    case InputKind::kTimeScale:  // pacing only: the caller changes its clock
      if (!(input.value >= 0.01 && input.value <= 100.0)) return Refused("time scale must be in [0.01, 100]");
      return {};
  }
  return Refused("unknown input kind " + std::to_string(static_cast<int>(input.kind)));
}

Outcome InputApplier::ApplyFaultOn(const Input& input) {
  try {
    Outcome o;
    o.value = sim_->AddFault(input.fault);
    return o;
  } catch (const std::invalid_argument& e) {
    return Refused(e.what());
  }
}

Outcome InputApplier::ApplyFaultOff(const Input& input) {
  if (!physics::IsFaultKind(input.argument)) return Refused("unknown fault kind " + std::to_string(input.argument));
  Outcome o;
  for (size_t id = 0; id < sim_->faults().size(); ++id) {
    const physics::Fault& f = sim_->faults()[id];
    if (static_cast<int>(f.kind) != input.argument || (input.crane >= 0 && f.crane != input.crane)) continue;
    o.value += sim_->ClearFault(static_cast<int>(id)) ? 1 : 0;
  }
  return o;
}

Outcome InputApplier::ApplyBacktrack(const Input& input) {
  const Snapshot* s = snapshots_.Find(input.argument);
  if (s == nullptr) {
    return Refused(input.argument == -1 ? "no snapshot kept yet"
                                        : "snapshot " + std::to_string(input.argument) + " is not kept");
  }
  const int number = s->number;
  sim_->Restore(s->state);
  queue_->Clear();
  snapshots_.DropAfter(number);
  snapshots_.RestartClock(sim_->time_s());
  ++backtracks_;
  Outcome o;
  o.value = number;
  return o;
}

bool InputApplier::AutomaticSnapshotDue(Input* out) const {
  if (!snapshots_.AutomaticDue(sim_->time_s())) return false;
  *out = Input{};
  out->step = sim_->step_count();
  out->kind = InputKind::kSnapshot;
  out->automatic = true;
  return true;
}

}  // namespace rig::session
