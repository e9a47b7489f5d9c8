#include "physics-proc/crane_links.h"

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
    : names_(std::move(crane_names)), settings_(settings), cranes_(names_.size()) {}

void CraneLinks::Event(int crane, std::string text, bool alarm, int8_t code) {
  events_.push_back({crane, std::move(text), alarm, code});
}

LinkVerdict CraneLinks::OnCommand(const crane_msgs::lcmt_operator_command& cmd, int64_t now_us) {
  auto reject = [&](LinkVerdict v) {
    ++rejected_[v];
    return v;
  };
  if (cmd.crane_index < 0 || cmd.crane_index >= static_cast<int>(cranes_.size())) {
    return reject(LinkVerdict::kRejectedBadCrane);
  }
  const int index = cmd.crane_index;
  Crane& c = cranes_[index];
  if (c.owner.empty()) {
    if (!cmd.claim || cmd.release_claim) return reject(LinkVerdict::kIgnoredUnclaimed);
  } else if (c.owner != cmd.station_id) {
    return reject(LinkVerdict::kRejectedNotOwner);
  }
  // Sequence numbers are per station; a restarted console starts a new sequence, which is why
  // a station's record is forgotten when its link is lost or it releases (see Tick).
  auto seq = last_sequence_.find(cmd.station_id);
  if (seq != last_sequence_.end() && cmd.sequence <= seq->second) return reject(LinkVerdict::kIgnoredStale);
  last_sequence_[cmd.station_id] = cmd.sequence;

  if (c.owner.empty()) ClaimBy(index, cmd.station_id);
  c.last_command_us = now_us;
  const bool reset = ApplyEStop(index, cmd);  // an e-stop in the releasing message still latches
  if (cmd.release_claim) {
    ReleaseClaim(index, cmd.station_id);
    return LinkVerdict::kAccepted;
  }
  ApplySticks(index, cmd, !reset);
  // Rigging requests act on their rising edge and only from an armed owner.
  if (c.armed && cmd.rigging_tie && !c.prev_tie) c.drive.tie_requested = true;
  if (c.armed && cmd.rigging_release && !c.prev_release) c.drive.release_requested = true;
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
  c.prev_tie = c.prev_release = c.prev_reset = false;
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
  last_sequence_.erase(station);
  UpdateState(index);
}

bool CraneLinks::ApplyEStop(int index, const crane_msgs::lcmt_operator_command& cmd) {
  Crane& c = cranes_[index];
  const bool reset_edge = cmd.e_stop_reset && !c.prev_reset;
  c.prev_reset = cmd.e_stop_reset;
  if (cmd.e_stop) {
    if (!c.drive.e_stop) {
      Event(index, "e-stop on " + names_[index] + " from " + cmd.station_id, true, 6);
      c.drive.e_stop_station = cmd.station_id;
    }
    c.drive.e_stop = true;
    c.armed = false;
    c.drive.interlock_mask = kAllAxesInterlocked;
  } else if (reset_edge && c.drive.e_stop) {
    Event(index, "e-stop on " + names_[index] + " (by " + c.drive.e_stop_station + ") reset by " + cmd.station_id,
          false, 9);
    c.drive.e_stop = false;
    c.drive.e_stop_station.clear();
    c.armed = false;  // re-arm at neutral with the dead-man held, in a later message
    return true;
  }
  return false;
}

void CraneLinks::ApplySticks(int index, const crane_msgs::lcmt_operator_command& cmd, bool may_arm) {
  Crane& c = cranes_[index];
  const auto sticks = SticksOf(cmd);
  const float band = static_cast<float>(settings_.neutral_band);
  bool neutral = true;
  for (float s : sticks) neutral = neutral && std::abs(s) < band;
  if (may_arm && !c.armed && !c.drive.e_stop && neutral && cmd.dead_man) {
    c.armed = true;
    c.drive.interlock_mask = 0;
    Event(index, names_[index] + " armed by " + cmd.station_id, false, 9);
  }
  if (c.armed && c.prev_dead_man && !cmd.dead_man) c.drive.interlock_mask = kAllAxesInterlocked;
  c.prev_dead_man = cmd.dead_man;
  std::array<double, crane::kAxisCount> out{};
  for (int axis = 0; axis < crane::kAxisCount; ++axis) {
    const uint8_t bit = static_cast<uint8_t>(1u << axis);
    // An axis is freed only by its stick at neutral while the dead-man is held: a stick parked
    // at neutral and deflected again before the dead-man is gripped stays interlocked.
    if (cmd.dead_man && std::abs(sticks[axis]) < band) c.drive.interlock_mask &= static_cast<uint8_t>(~bit);
    const bool moves = c.armed && cmd.dead_man && (c.drive.interlock_mask & bit) == 0;
    out[axis] = moves ? sticks[axis] : 0.0;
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

void CraneLinks::Tick(int64_t now_us) {
  const int64_t limit_us = static_cast<int64_t>(settings_.watchdog_s * 1e6);
  for (size_t i = 0; i < cranes_.size(); ++i) {
    Crane& c = cranes_[i];
    if (c.owner.empty() || now_us - c.last_command_us <= limit_us) continue;
    ++link_losses_;
    last_loss_detect_s_ = (now_us - c.last_command_us) * 1e-6;
    Event(static_cast<int>(i), "link to " + c.owner + " lost: " + names_[i] + " held", true, 5);
    last_sequence_.erase(c.owner);
    c.owner.clear();
    c.armed = false;
    c.link_lost = true;
    c.drive.sticks = {};
    c.drive.interlock_mask = kAllAxesInterlocked;
    c.prev_tie = c.prev_release = false;
    UpdateState(static_cast<int>(i));
  }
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
