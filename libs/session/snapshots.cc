#include "session/snapshots.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rig::session {

SnapshotRing::SnapshotRing(SnapshotSettings settings)
    : settings_(settings),
      manual_(static_cast<size_t>(std::max(0, settings.manual_slots))),
      automatic_(static_cast<size_t>(std::max(0, settings.automatic_slots))),
      next_auto_s_(settings.auto_every_s) {
  if (settings.manual_slots < 1 || settings.manual_slots > 256 || settings.automatic_slots < 0 ||
      settings.automatic_slots > 256) {
    throw std::invalid_argument("snapshots: manual_slots must be in [1, 256] and automatic_slots in [0, 256]");
  }
  if (!std::isfinite(settings.auto_every_s) || !(settings.auto_every_s == 0.0 || settings.auto_every_s >= 0.1)) {
    throw std::invalid_argument("snapshots: auto_every_s must be 0 (none) or at least 0.1 s of sim time");
  }
}

int SnapshotRing::Take(const physics::Simulation& sim, bool automatic, const std::string& label, int number) {
  if (number == 0) number = last_number_ + 1;
  if (number <= last_number_ || number > kMaxSnapshotNumber) return 0;
  std::vector<Snapshot>& ring = automatic ? automatic_ : manual_;
  if (ring.empty()) return 0;
  size_t& next = automatic ? next_automatic_ : next_manual_;
  Snapshot& s = ring[next];
  next = (next + 1) % ring.size();
  s.number = number;
  s.automatic = automatic;
  s.step = sim.step_count();
  s.time_s = sim.time_s();
  s.label = label;
  s.state = sim.Save();
  last_number_ = number;
  if (automatic) RestartClock(sim.time_s());
  return number;
}

void SnapshotRing::KeepStart(const physics::Simulation& sim) {
  start_.number = 0;
  start_.automatic = false;
  start_.step = sim.step_count();
  start_.time_s = sim.time_s();
  start_.label = "session start";
  start_.state = sim.Save();
  has_start_ = true;
}

void SnapshotRing::RestartClock(double time_s) {
  // On the grid of whole periods (10 s, 20 s, ...), whatever came before: a backtrack does not
  // shift it, and a re-run takes its snapshots at the same steps.
  if (settings_.auto_every_s <= 0.0) return;
  next_auto_s_ = (std::floor(time_s / settings_.auto_every_s + 1e-9) + 1.0) * settings_.auto_every_s;
}

bool SnapshotRing::AutomaticDue(double time_s) const {
  return settings_.auto_every_s > 0.0 && !automatic_.empty() &&
         time_s >= next_auto_s_ - 1e-9 * std::max(1.0, next_auto_s_);
}

void SnapshotRing::DropAfter(int number) {
  for (auto* ring : {&manual_, &automatic_}) {
    for (Snapshot& s : *ring) {
      if (s.number > number) s.number = 0;
    }
  }
}

const Snapshot* SnapshotRing::Find(int number) const {
  if (number == 0) return has_start_ ? &start_ : nullptr;
  const Snapshot* best = nullptr;
  for (const auto* ring : {&manual_, &automatic_}) {
    for (const Snapshot& s : *ring) {
      if (s.number == 0) continue;
      if (number == s.number) return &s;
      if (number == -1 && (best == nullptr || s.number > best->number)) best = &s;
    }
  }
  return number == -1 ? best : nullptr;
}

std::vector<const Snapshot*> SnapshotRing::List() const {
  std::vector<const Snapshot*> out;
  for (const auto* ring : {&manual_, &automatic_}) {
    for (const Snapshot& s : *ring) {
      if (s.number != 0) out.push_back(&s);
    }
  }
  std::sort(out.begin(), out.end(), [](const Snapshot* a, const Snapshot* b) { return a->number < b->number; });
  return out;
}

}  // namespace rig::session
