#include "physics-proc/crane_links.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace rig::physics_proc {
namespace {

// The command's sticks in crane::Axis order (travel, slew, luff, hoist), operator sense.
std::array<float, crane::kAxisCount> SticksOf(const crane_msgs::lcmt_operator_command& c) {
  return {c.travel_forward, c.slew_left, c.boom_up, c.hoist_up};
}

}  // namespace

const char* LinkVerdictName(LinkVerdict verdict) {
  switch (verdict) {
    case LinkVerdict::kAccepted: return "accepted";
    case LinkVerdict::kRejectedNotOwner: return "not-owner";
    case LinkVerdict::kIgnoredUnclaimed: return "unclaimed";
    case LinkVerdict::kIgnoredStale: return "stale-sequence";
    case LinkVerdict::kRejectedBadCrane: return "bad-crane";
    case LinkVerdict::kRejectedWrongCrane: return "wrong-crane";
    case LinkVerdict::kRejectedIdentity: return "identity";
  }
  return "?";
}

const char* ControlStateName(ControlState state) {
  switch (state) {
    case ControlState::kRunning: return "running";
    case ControlState::kNotArmed: return "not armed";
    case ControlState::kEStop: return "e-stop";
    case ControlState::kLinkLost: return "link lost";
    case ControlState::kFree: return "free";
    case ControlState::kDeadManReleased: return "dead-man released";
  }
  return "?";
}

CraneLinks::CraneLinks(std::vector<std::string> crane_names, LinkSettings settings)
    : names_(std::move(crane_names)), settings_(settings), cranes_(names_.size()) {
  for (Crane& c : cranes_) c.pressers.reserve(8);
}

void CraneLinks::Event(int crane, std::string text, bool alarm, int8_t code) {
  events_.push_back({crane, std::move(text), alarm, code});
}

LinkVerdict CraneLinks::OnCommand(const crane_msgs::lcmt_operator_command& cmd, const Station& signer,
                                  int64_t now_us, double sim_s) {
  auto reject = [&](LinkVerdict v) {
    ++rejected_[v];
    return v;
  };
  if (cmd.station_id != signer.id || !signer.operates) return reject(LinkVerdict::kRejectedIdentity);
  if (cmd.crane_index < 0 || cmd.crane_index >= static_cast<int>(cranes_.size())) {
    return reject(LinkVerdict::kRejectedBadCrane);
  }
  // The sequence high-water mark is kept per station for the whole session: a message from
  // before a release or a link loss can never be played back (a restarted console starts its
  // sequence at the wall clock, above everything it sent before).
  auto seq = last_sequence_.find(cmd.station_id);
  if (seq != last_sequence_.end() && cmd.sequence <= seq->second) return reject(LinkVerdict::kIgnoredStale);
  last_sequence_[cmd.station_id] = cmd.sequence;

  const int index = cmd.crane_index;
  Crane& c = cranes_[index];
  // E-stop first: it counts from every operator, for any crane, owner or not.
  const bool reset = ApplyEStopBits(index, cmd, signer, now_us);
  if (signer.crane != index) return reject(LinkVerdict::kRejectedWrongCrane);
  if (c.owner.empty()) {
    if (!cmd.claim || cmd.release_claim) return reject(LinkVerdict::kIgnoredUnclaimed);
    ClaimBy(index, cmd.station_id);
  } else if (c.owner != cmd.station_id) {
    return reject(LinkVerdict::kRejectedNotOwner);
  }
  c.last_command_us = now_us;
  c.last_command_sim_s = sim_s;
  if (cmd.release_claim || !cmd.claim) {  // an owner that no longer claims has let go
    ReleaseClaim(index, cmd.station_id);
    return LinkVerdict::kAccepted;
  }
  ApplySticks(index, cmd, !reset);
  // Rigging requests act on their rising edge, only from an armed owner holding the dead-man.
  const bool hands_on = c.armed && cmd.dead_man;
  if (hands_on && cmd.rigging_tie && !c.prev_tie) c.drive.tie_requested = true;
  if (hands_on && cmd.rigging_release && !c.prev_release) c.drive.release_requested = true;
  c.prev_tie = cmd.rigging_tie;
  c.prev_release = cmd.rigging_release;
  UpdateState(index);
  return LinkVerdict::kAccepted;
}

void CraneLinks::ClaimBy(int index, const std::string& station) {
  Crane& c = cranes_[index];
  c.owner = station;
  c.armed = false;
  c.link_lost = false;
  c.prev_dead_man = false;
  c.prev_tie = c.prev_release = false;
  c.drive.interlock_mask = kAllAxesInterlocked;
  Event(index, station + " claimed " + names_[index], false, 9);
}

void CraneLinks::ReleaseClaim(int index, const std::string& station) {
  Crane& c = cranes_[index];
  Event(index, station + " released " + names_[index], false, 9);
  c.owner.clear();
  c.armed = false;
  c.drive.sticks = {};
  c.drive.interlock_mask = kAllAxesInterlocked;
  UpdateState(index);
}

void CraneLinks::Latch(int index, const std::string& by, int64_t now_us) {
  Crane& c = cranes_[index];
  if (c.pressers.empty()) {
    Event(index, "e-stop on " + names_[index] + " from " + by, true, 6);
    c.e_stop_received_us = now_us;
  }
  if (std::find(c.pressers.begin(), c.pressers.end(), by) == c.pressers.end()) c.pressers.push_back(by);
  PublishPressers(index);
  c.drive.e_stop = true;
  c.armed = false;
  c.drive.sticks = {};
  c.drive.interlock_mask = kAllAxesInterlocked;
  UpdateState(index);
}

void CraneLinks::PublishPressers(int index) {
  Crane& c = cranes_[index];
  std::string& out = c.drive.e_stop_station;
  out.clear();
  const int shown = std::min(static_cast<int>(c.pressers.size()), kMaxPressersShown);
  for (int i = 0; i < shown; ++i) out += (i > 0 ? ", " : "") + c.pressers[i];
  if (static_cast<int>(c.pressers.size()) > shown) {
    out += " +" + std::to_string(c.pressers.size() - shown) + " more";
  }
}

bool CraneLinks::Withdraw(int index, const std::string& by, bool all) {
  Crane& c = cranes_[index];
  const std::string before = c.drive.e_stop_station;
  const auto it = std::find(c.pressers.begin(), c.pressers.end(), by);
  if (!all && it == c.pressers.end()) return false;
  if (all) {
    c.pressers.clear();
  } else {
    c.pressers.erase(it);
  }
  PublishPressers(index);
  if (!c.pressers.empty()) {
    Event(index, by + " withdrew its e-stop on " + names_[index] + ": still latched by " + c.drive.e_stop_station,
          true, 6);
    return true;
  }
  Event(index, "e-stop on " + names_[index] + " (by " + before + ") reset by " + by, false, 9);
  c.drive.e_stop = false;
  c.e_stop_received_us = 0;
  c.armed = false;  // the owner re-arms at neutral with the dead-man held, in a later message
  UpdateState(index);
  return true;
}

void CraneLinks::EStop(int crane, const Station& by, int64_t now_us) {
  const bool every = crane < 0 || (shared_load_ && settings_.e_stop_holds_shared_load);
  for (int i = 0; i < static_cast<int>(cranes_.size()); ++i) {
    if (every || i == crane) Latch(i, by.id, now_us);
  }
}

void CraneLinks::set_shared_load(bool shared, int64_t now_us) {
  const bool rising = shared && !shared_load_;
  shared_load_ = shared;
  if (!rising || !settings_.e_stop_holds_shared_load) return;
  // Tying a latched crane to the load ties the latch too: every press holds every crane.
  for (int from = 0; from < static_cast<int>(cranes_.size()); ++from) {
    for (const std::string& by : std::vector<std::string>(cranes_[from].pressers)) {
      for (int to = 0; to < static_cast<int>(cranes_.size()); ++to) {
        if (to != from) Latch(to, by, now_us);
      }
    }
  }
}

bool CraneLinks::Reset(int crane, const Station& by) {
  bool withdrew = false, latched = false;
  for (int i = 0; i < static_cast<int>(cranes_.size()); ++i) {
    if (cranes_[i].pressers.empty()) continue;
    latched = true;
    if (by.instructor) {
      // The instructor clears every press on the cranes it names.
      if (crane < 0 || i == crane) withdrew = Withdraw(i, by.id, true) || withdrew;
    } else {
      // An operator withdraws its own presses, wherever they are.
      withdrew = Withdraw(i, by.id, false) || withdrew;
    }
  }
  if (withdrew || !latched) return true;
  for (int i = 0; i < static_cast<int>(cranes_.size()); ++i) {
    if (cranes_[i].pressers.empty() || (crane >= 0 && i != crane && !by.instructor)) continue;
    Event(i, "e-stop reset by " + by.id + " refused: only " + cranes_[i].drive.e_stop_station +
                 " or the instructor may reset the e-stop on " + names_[i],
          true, 6);
  }
  return false;
}

bool CraneLinks::ApplyEStopBits(int index, const crane_msgs::lcmt_operator_command& cmd, const Station& signer,
                                int64_t now_us) {
  bool& prev = prev_reset_[signer.id];  // per station: its button, whichever crane it names
  const bool reset_edge = cmd.e_stop_reset && !prev;
  prev = cmd.e_stop_reset;
  if (cmd.e_stop) {
    EStop(index, signer, now_us);
    return false;
  }
  if (!reset_edge) return false;
  bool latched = false;
  for (const Crane& other : cranes_) latched = latched || other.drive.e_stop;
  if (!latched) return false;
  Reset(index, signer);
  return true;
}

void CraneLinks::ApplySticks(int index, const crane_msgs::lcmt_operator_command& cmd, bool may_arm) {
  Crane& c = cranes_[index];
  const auto sticks = SticksOf(cmd);
  const float band = static_cast<float>(settings_.neutral_band);
  bool neutral = true;
  for (float s : sticks) neutral = neutral && std::abs(s) < band;
  if (may_arm && !c.armed && c.powered && !c.drive.e_stop && neutral && cmd.dead_man) {
    c.armed = true;
    c.drive.interlock_mask = 0;
    Event(index, names_[index] + " armed by " + cmd.station_id, false, 9);
  }
  if (c.armed && c.prev_dead_man && !cmd.dead_man) c.drive.interlock_mask = kAllAxesInterlocked;
  c.prev_dead_man = cmd.dead_man;
  std::array<double, crane::kAxisCount> out{};
  for (int axis = 0; axis < crane::kAxisCount; ++axis) {
    const uint8_t bit = static_cast<uint8_t>(1u << axis);
    const bool at_neutral = std::abs(sticks[axis]) < band;
    // An axis is freed only by its stick at neutral while the dead-man is held: a stick parked
    // at neutral and deflected again before the dead-man is gripped stays interlocked.
    if (cmd.dead_man && at_neutral) c.drive.interlock_mask &= static_cast<uint8_t>(~bit);
    // From neutral an axis moves only once its stick has left the neutral band (a stick resting
    // just inside it does not creep); once engaged, small values pass for a fine approach, and
    // the axis disengages at exact neutral.
    const bool free = c.armed && cmd.dead_man && (c.drive.interlock_mask & bit) == 0;
    if (!free || sticks[axis] == 0.0f) c.engaged_mask &= static_cast<uint8_t>(~bit);
    if (free && !at_neutral) c.engaged_mask |= bit;
    out[axis] = free && (c.engaged_mask & bit) != 0 ? sticks[axis] : 0.0;
  }
  c.drive.sticks = {out[crane::kTravel], out[crane::kSlew], out[crane::kLuff], out[crane::kHoist]};
}

void CraneLinks::UpdateState(int index) {
  Crane& c = cranes_[index];
  CraneDrive& d = c.drive;
  d.held = !c.armed || d.e_stop;
  if (d.e_stop) {
    d.state = ControlState::kEStop;
  } else if (c.owner.empty()) {
    d.state = c.link_lost ? ControlState::kLinkLost : ControlState::kFree;
  } else if (!c.armed) {
    d.state = ControlState::kNotArmed;
  } else {
    d.state = c.prev_dead_man ? ControlState::kRunning : ControlState::kDeadManReleased;
  }
}

void CraneLinks::Tick(int64_t now_us, double sim_s) {
  const int64_t limit_us = static_cast<int64_t>(settings_.watchdog_s * 1e6);
  for (size_t i = 0; i < cranes_.size(); ++i) {
    Crane& c = cranes_[i];
    if (c.owner.empty()) continue;
    const bool wall_quiet = now_us - c.last_command_us > limit_us;
    const bool sim_quiet = sim_s - c.last_command_sim_s > settings_.watchdog_sim_s;
    if (!wall_quiet && !sim_quiet) continue;
    ++link_losses_;
    last_loss_detect_s_ = (now_us - c.last_command_us) * 1e-6;
    Event(static_cast<int>(i),
          "link to " + c.owner + " lost (" + (wall_quiet ? "wall" : "sim") + " watchdog): " + names_[i] + " held", true,
          5);
    c.owner.clear();
    c.armed = false;
    c.link_lost = true;
    c.drive.sticks = {};
    c.drive.interlock_mask = kAllAxesInterlocked;
    c.prev_tie = c.prev_release = false;
    UpdateState(static_cast<int>(i));
  }
}

void CraneLinks::DisarmAll(double sim_s, const std::string& why) {
  for (size_t i = 0; i < cranes_.size(); ++i) {
    cranes_[i].last_command_sim_s = sim_s;
    Disarm(static_cast<int>(i), why);
  }
}

void CraneLinks::Disarm(int index, const std::string& why) {
  Crane& c = cranes_[index];
  c.armed = false;
  c.drive.sticks = {};
  c.drive.interlock_mask = kAllAxesInterlocked;
  c.engaged_mask = 0;
  c.drive.tie_requested = c.drive.release_requested = false;
  UpdateState(index);
  Event(index, names_[index] + " not armed: " + why + " (re-arm at neutral)", false, 9);
}

void CraneLinks::SetPowered(int index, bool powered, const std::string& why) {
  Crane& c = cranes_[index];
  if (c.powered == powered) return;
  c.powered = powered;
  if (!powered) Disarm(index, why);
}

void CraneLinks::TakeRequests(int crane) {
  cranes_[crane].drive.tie_requested = false;
  cranes_[crane].drive.release_requested = false;
}

int64_t CraneLinks::rejected(LinkVerdict verdict) const {
  auto it = rejected_.find(verdict);
  return it == rejected_.end() ? 0 : it->second;
}

std::vector<LinkEvent> CraneLinks::TakeEvents() {
  std::vector<LinkEvent> out;
  out.swap(events_);
  return out;
}

}  // namespace rig::physics_proc
