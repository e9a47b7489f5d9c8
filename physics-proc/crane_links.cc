#include "physics-proc/crane_links.h"

#include <cmath>

namespace rig::physics_proc {

const char* LinkVerdictName(LinkVerdict verdict) {
  switch (verdict) {
    case LinkVerdict::kAccepted: return "accepted";
    case LinkVerdict::kRejectedNotOwner: return "not-owner";
    case LinkVerdict::kRejectedNoClaim: return "no-claim";
    case LinkVerdict::kIgnoredStale: return "stale-sequence";
    case LinkVerdict::kRejectedBadCrane: return "bad-crane";
  }
  return "?";
}

CraneLinks::CraneLinks(std::vector<std::string> crane_names, LinkSettings settings)
    : names_(std::move(crane_names)), settings_(settings), cranes_(names_.size()) {}

LinkVerdict CraneLinks::OnCommand(const crane_msgs::lcmt_operator_command& cmd, int64_t now_us) {
  auto reject = [&](LinkVerdict v) {
    ++rejected_[v];
    return v;
  };
  if (cmd.crane_index < 0 || cmd.crane_index >= static_cast<int>(cranes_.size())) {
    return reject(LinkVerdict::kRejectedBadCrane);
  }
  Crane& c = cranes_[cmd.crane_index];
  const std::string& name = names_[cmd.crane_index];
  if (c.owner.empty()) {
    if (!cmd.claim) return reject(LinkVerdict::kRejectedNoClaim);
  } else if (c.owner != cmd.station_id) {
    return reject(LinkVerdict::kRejectedNotOwner);
  }
  // Sequence numbers are per station; a restarted console starts a new sequence, which is why
  // a station's record is forgotten when its link is lost (see Tick).
  auto seq = last_sequence_.find(cmd.station_id);
  if (seq != last_sequence_.end() && cmd.sequence <= seq->second) return reject(LinkVerdict::kIgnoredStale);
  last_sequence_[cmd.station_id] = cmd.sequence;

  if (c.owner.empty()) {
    c.owner = cmd.station_id;
    c.armed = false;
    c.drive.held = true;
    events_.push_back({static_cast<int>(cmd.crane_index), cmd.station_id + " claimed " + name, false, 0});
  }
  c.last_command_us = now_us;
  if (cmd.release_claim) {
    events_.push_back({static_cast<int>(cmd.crane_index), cmd.station_id + " released " + name, false, 0});
    c.owner.clear();
    c.armed = false;
    c.drive.held = true;
    c.drive.sticks = {};
    last_sequence_.erase(cmd.station_id);
    return LinkVerdict::kAccepted;
  }
  const bool neutral = std::abs(cmd.travel_forward) < settings_.neutral_band &&
                       std::abs(cmd.slew_left) < settings_.neutral_band &&
                       std::abs(cmd.boom_up) < settings_.neutral_band &&
                       std::abs(cmd.hoist_up) < settings_.neutral_band;
  if (cmd.e_stop) {
    if (!c.drive.e_stop) {
      events_.push_back({static_cast<int>(cmd.crane_index), "e-stop on " + name + " from " + cmd.station_id, true, 6});
    }
    c.drive.e_stop = true;
    c.armed = false;
  } else if (!c.armed && neutral && cmd.dead_man) {
    c.armed = true;
    c.drive.e_stop = false;
    events_.push_back({static_cast<int>(cmd.crane_index), name + " armed by " + cmd.station_id, false, 0});
  }
  c.drive.held = !c.armed;
  if (c.armed && cmd.dead_man) {
    c.drive.sticks.travel_forward = cmd.travel_forward;
    c.drive.sticks.slew_left = cmd.slew_left;
    c.drive.sticks.boom_up = cmd.boom_up;
    c.drive.sticks.hoist_up = cmd.hoist_up;
  } else {
    c.drive.sticks = {};
  }
  // Rigging requests act on their rising edge and only from an armed owner.
  if (c.armed && cmd.rigging_tie && !c.prev_tie) c.drive.tie_requested = true;
  if (c.armed && cmd.rigging_release && !c.prev_release) c.drive.release_requested = true;
  c.prev_tie = cmd.rigging_tie;
  c.prev_release = cmd.rigging_release;
  return LinkVerdict::kAccepted;
}

void CraneLinks::Tick(int64_t now_us) {
  const int64_t limit_us = static_cast<int64_t>(settings_.watchdog_s * 1e6);
  for (size_t i = 0; i < cranes_.size(); ++i) {
    Crane& c = cranes_[i];
    if (c.owner.empty() || now_us - c.last_command_us <= limit_us) continue;
    ++link_losses_;
    last_loss_detect_s_ = (now_us - c.last_command_us) * 1e-6;
    events_.push_back({static_cast<int>(i), "link to " + c.owner + " lost: " + names_[i] + " held", true, 5});
    last_sequence_.erase(c.owner);
    c.owner.clear();
    c.armed = false;
    c.drive.held = true;
    c.drive.sticks = {};
    c.prev_tie = c.prev_release = false;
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
