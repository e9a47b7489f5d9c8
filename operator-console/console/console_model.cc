#include "console/console_model.h"

#include <cstdio>

namespace rig::console {

const char* LinkStateName(LinkState state) {
  switch (state) {
    case LinkState::kWaiting:
      return "waiting";
    case LinkState::kUp:
      return "up";
    case LinkState::kLost:
      return "lost";
  }
  return "?";
}

ConsoleModel::ConsoleModel(int own_crane, std::string station_id, double link_timeout_s)
    : own_crane_(own_crane),
      station_id_(std::move(station_id)),
      link_timeout_us_(static_cast<int64_t>(link_timeout_s * 1e6)) {}

void ConsoleModel::OnWorldState(const crane_msgs::lcmt_world_state& world, int64_t now_us) {
  world_ = world;  // reuses the vectors' storage once they have grown
  has_world_ = true;
  last_world_us_ = now_us;
  ++world_states_;
  link_ = LinkState::kUp;
}

void ConsoleModel::OnEvent(const crane_msgs::lcmt_alarm& alarm, int64_t now_us) {
  ++events_received_;
  if (events_.size() >= kMaxEvents) events_.pop_back();
  events_.push_front({now_us, alarm});
}

void ConsoleModel::OnHeartbeat(const crane_msgs::lcmt_heartbeat& heartbeat, int64_t now_us) {
  ++heartbeats_received_;
  HeartbeatEntry& entry = heartbeats_[heartbeat.process + "/" + heartbeat.station_id];
  entry.received_us = now_us;
  entry.heartbeat = heartbeat;
}

void ConsoleModel::Tick(int64_t now_us) {
  if (link_ == LinkState::kUp && now_us - last_world_us_ > link_timeout_us_) {
    link_ = LinkState::kLost;
    ++link_losses_;
  }
}

double ConsoleModel::world_state_age_s(int64_t now_us) const {
  return has_world_ ? static_cast<double>(now_us - last_world_us_) * 1e-6 : -1.0;
}

const crane_msgs::lcmt_crane_state* ConsoleModel::CraneWithIndex(int index) const {
  if (!has_world_) return nullptr;
  for (const auto& c : world_.cranes) {
    if (c.crane_index == index) return &c;
  }
  return nullptr;
}

const crane_msgs::lcmt_crane_state* ConsoleModel::own_crane() const { return CraneWithIndex(own_crane_); }

const crane_msgs::lcmt_crane_state* ConsoleModel::partner_crane() const {
  return CraneWithIndex(own_crane_ == 0 ? 1 : 0);
}

bool ConsoleModel::owned_by_other() const {
  const crane_msgs::lcmt_crane_state* own = own_crane();
  return own != nullptr && !own->owner_station.empty() && own->owner_station != station_id_;
}

std::vector<Banner> ConsoleModel::Banners(const LocalControls& local, int64_t now_us) const {
  std::vector<Banner> danger, warning, info;
  char text[256];
  if (link_ == LinkState::kWaiting) {
    danger.push_back({Level::kDanger, "NO PHYSICS LINK - waiting for the first world state"});
  } else if (link_ == LinkState::kLost) {
    std::snprintf(text, sizeof text, "PHYSICS LINK LOST - no world state for %.1f s - sticks sent neutral",
                  world_state_age_s(now_us));
    danger.push_back({Level::kDanger, text});
  }
  const crane_msgs::lcmt_crane_state* own = own_crane();
  if (has_world_ && own == nullptr) {
    std::snprintf(text, sizeof text, "crane %d is not in the world state", own_crane_);
    danger.push_back({Level::kDanger, text});
  }
  if (has_world_ && world_.run_state == 3) {
    danger.push_back({Level::kDanger, "SIMULATION STOPPED by the numerical guard"});
  } else if (has_world_ && world_.run_state == 2) {
    info.push_back({Level::kInfo, "Session finished"});
  } else if (has_world_ && world_.run_state == 1) {
    info.push_back({Level::kInfo, "Session paused by the instructor"});
  }
  if (local.e_stop) {
    danger.push_back({Level::kDanger, "E-STOP REQUESTED - press E (or the e-stop button) to clear"});
  }
  const bool others = owned_by_other();
  if (own != nullptr && !others) {
    if (own->control_state == 2 && !local.e_stop) {
      danger.push_back({Level::kDanger, "E-STOP latched - release sticks to neutral with the dead-man held to re-arm"});
    } else if (own->control_state == 1 && !local.e_stop) {
      warning.push_back({Level::kWarning, local.dead_man || local.scripted
                                              ? "HELD - release sticks to neutral to re-arm"
                                              : "HELD - release sticks to neutral and hold the dead-man to re-arm"});
    }
    if (own->lmi_state == 2) {
      danger.push_back({Level::kDanger, "LMI LIMIT - blocked: " + BlockedMotions(own->lmi_blocked_mask)});
    } else if (own->lmi_state == 1) {
      warning.push_back({Level::kWarning, "LMI warning - above 90 % of the rated capacity"});
    }
    if (!own->tandem_ok) {
      warning.push_back({Level::kWarning, "TANDEM derating exceeded (1.2 x hook load over the chart)"});
    }
  }
  if (others) {
    warning.push_back(
        {Level::kWarning, "Crane owned by station '" + own->owner_station + "' - this console's commands are ignored"});
  }
  if (local.awaiting_neutral) {
    warning.push_back({Level::kWarning, "LINK RESTORED - return every stick to neutral"});
  }
  if (!local.scripted && !local.dead_man && link_ok() && own != nullptr && !others && own->control_state == 0) {
    info.push_back({Level::kInfo, "Hold SPACE (dead-man) to move the crane"});
  }
  std::vector<Banner> out;
  for (auto* list : {&danger, &warning, &info}) out.insert(out.end(), list->begin(), list->end());
  return out;
}

}  // namespace rig::console
