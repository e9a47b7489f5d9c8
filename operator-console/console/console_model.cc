#include "console/console_model.h"

#include <algorithm>
#include <cstdio>
#include <vector>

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

std::string PhysicsStatusText(LinkState link, double world_states_per_s, double real_time_factor, double age_s) {
  char text[160];
  switch (link) {
    case LinkState::kWaiting:
      return "physics: waiting for the first world state";
    case LinkState::kLost:
      std::snprintf(text, sizeof text, "physics: LOST - no world state for %.1f s", age_s);
      return text;
    case LinkState::kUp:
      break;
  }
  std::snprintf(text, sizeof text, "physics: up, %.0f world states/s,\nreal-time factor %.2f (sim s per wall s)",
                world_states_per_s, real_time_factor);
  return text;
}

ConsoleModel::ConsoleModel(int own_crane, std::string station_id, double link_timeout_s, double max_time_jump_s)
    : own_crane_(own_crane),
      station_id_(std::move(station_id)),
      link_timeout_us_(static_cast<int64_t>(link_timeout_s * 1e6)),
      max_time_jump_us_(static_cast<int64_t>(max_time_jump_s * 1e6)) {}

bool ConsoleModel::OnWorldState(const crane_msgs::lcmt_world_state& world, int64_t now_us) {
  const bool seek = replay_ && has_world_ && ReplaySeek(world, now_us);
  if (has_world_ && !replay_) {
    if (world.boot_id != world_.boot_id) {
      epoch_change_ = "physics restarted";
      restarted_ = true;
      ++physics_restarts_;
    } else if (world.epoch < world_.epoch || (world.epoch == world_.epoch && world.utime < world_.utime)) {
      ++refused_out_of_order_;  // sent before the backtrack, or overtaken on the way: not the world now
      return false;
    } else if (world.epoch != world_.epoch) {
      epoch_change_ = "backtrack";
    } else if (world.utime - world_.utime > max_time_jump_us_) {
      const bool agrees = far_run_ > 0 && world.utime > far_last_utime_ &&
                          world.utime - far_last_utime_ <= max_time_jump_us_;
      far_run_ = agrees ? far_run_ + 1 : 1;
      far_last_utime_ = world.utime;
      const bool after_loss = now_us - last_world_us_ > link_timeout_us_;
      if (!after_loss && far_run_ < kReanchorAfter) {
        ++refused_time_jumps_;
        return false;
      }
      ++reanchors_;  // a real jump: adopt it
    }
  }
  far_run_ = 0;
  if (!has_world_ || seek || world.boot_id != world_.boot_id || world.epoch != world_.epoch) {
    active_alarms_.clear();  // sim time starts again: an alarm of the new timeline is new
  }
  world_ = world;  // reuses the vectors' storage once they have grown
  has_world_ = true;
  last_world_us_ = now_us;
  if (world_states_ == 0 || world.utime < lowest_utime_) lowest_utime_ = world.utime;
  if (world_states_ == 0 || world.utime > highest_utime_) highest_utime_ = world.utime;
  ++world_states_;
  link_ = LinkState::kUp;
  const crane_msgs::lcmt_crane_state* own = own_crane();
  if (own != nullptr && own->owner_station == station_id_) restarted_ = false;
  ++rate_window_states_;
  LogRaisedAlarms(world, now_us);
  return true;
}

bool ConsoleModel::ReplaySeek(const crane_msgs::lcmt_world_state& w, int64_t now_us) {
  // The player's seeks land on recorded states; a jump of a few intervals is lost packets, not a seek.
  const int64_t gap = w.utime - world_.utime;
  const int64_t interval = replay_interval_us_ > 0 ? replay_interval_us_ : kReplayFirstIntervalUs;
  const bool seek = w.boot_id != world_.boot_id || w.epoch != world_.epoch || gap < 0 ||
                    gap > kReplaySeekIntervals * interval;
  if (!seek) {
    // A shorter gap is the interval at once; a longer one (a lost state, or a faster time scale
    // in the recording) only moves it a quarter of the way, so that one lost state does not hide
    // the next seek.
    if (gap > 0) {
      replay_interval_us_ = replay_interval_us_ == 0 || gap < replay_interval_us_
                                ? gap
                                : replay_interval_us_ + (gap - replay_interval_us_) / 4;
    }
    return false;
  }
  ++replay_seeks_;
  // Measured again from the states after the seek: a recording whose time scale changed (every
  // state a "jump" of the old interval) looks like one seek, not like a seek at every state.
  replay_interval_us_ = 0;
  far_run_ = 0;
  restarted_ = false;
  // What the recording had not shown yet at the new time leaves the list (a backward seek); the
  // events between the two times of a forward seek were never played, so none are listed.
  events_.erase(std::remove_if(events_.begin(), events_.end(),
                               [&w](const EventEntry& e) { return e.alarm.utime > w.utime; }),
                events_.end());
  char text[64];
  std::snprintf(text, sizeof text, "replay moved to sim %.1f s", static_cast<double>(w.utime) * 1e-6);
  EventEntry entry;
  entry.received_us = now_us;
  entry.alarm.utime = w.utime;
  entry.alarm.crane_index = -1;
  entry.alarm.text = text;
  entry.replay_seek = true;
  ListEvent(entry);
  epoch_change_ = text;
  return true;
}

void ConsoleModel::ListEvent(const EventEntry& entry) {
  if (events_.size() >= kMaxEvents) events_.pop_back();
  events_.push_front(entry);
}

void ConsoleModel::LogRaisedAlarms(const crane_msgs::lcmt_world_state& world, int64_t now_us) {
  const int64_t repeat_us = static_cast<int64_t>(kAlarmRepeatS * 1e6);
  for (const crane_msgs::lcmt_alarm& a : world.alarms) {
    if (!RaisedOnlyInWorldState(a.code)) continue;
    const std::string key = std::to_string(a.code) + "/" + std::to_string(a.crane_index) + "/" + a.object_a + "/" +
                            std::to_string(a.severity);
    auto it = active_alarms_.find(key);
    const bool fresh = it == active_alarms_.end() || world.utime - it->second > repeat_us;
    if (it == active_alarms_.end()) {
      if (active_alarms_.size() >= kMaxActiveAlarmKeys) {
        // Forget the longest gone (a hostile or very busy site must not grow the table).
        auto oldest = active_alarms_.begin();
        for (auto j = active_alarms_.begin(); j != active_alarms_.end(); ++j) {
          if (j->second < oldest->second) oldest = j;
        }
        active_alarms_.erase(oldest);
      }
      it = active_alarms_.emplace(key, world.utime).first;
    }
    it->second = world.utime;
    if (!fresh) continue;
    ++alarms_raised_;
    EventEntry entry{now_us, a, true};
    entry.alarm.utime = world.utime;
    ListEvent(entry);
  }
}

std::string ConsoleModel::TakeEpochChange() {
  std::string out;
  out.swap(epoch_change_);
  return out;
}

void ConsoleModel::OnEvent(const crane_msgs::lcmt_alarm& alarm, int64_t now_us) {
  ++events_received_;
  if (!ShownInEventList(alarm.code)) return;  // counted, not listed
  ListEvent({now_us, alarm, false});
}

void ConsoleModel::OnHeartbeat(const crane_msgs::lcmt_heartbeat& heartbeat, const std::string& signer,
                               int64_t now_us) {
  ++heartbeats_received_;
  const std::string key = (signer.empty() ? heartbeat.station_id : signer) + "/" + heartbeat.process;
  if (heartbeats_.size() >= kMaxHeartbeatSources && heartbeats_.count(key) == 0) {
    auto oldest = heartbeats_.begin();
    for (auto it = heartbeats_.begin(); it != heartbeats_.end(); ++it) {
      if (it->second.received_us < oldest->second.received_us) oldest = it;
    }
    heartbeats_.erase(oldest);
  }
  HeartbeatEntry& entry = heartbeats_[key];
  entry.received_us = now_us;
  entry.heartbeat = heartbeat;
}

void ConsoleModel::Tick(int64_t now_us) {
  if (rate_window_start_us_ < 0) rate_window_start_us_ = now_us;
  if (now_us - rate_window_start_us_ >= 1000000) {
    world_state_rate_hz_ =
        static_cast<double>(rate_window_states_) * 1e6 / static_cast<double>(now_us - rate_window_start_us_);
    rate_window_start_us_ = now_us;
    rate_window_states_ = 0;
  }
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

namespace {

// "slew, hoist" for the interlock bits (crane::Axis order), in the operator's words.
std::string InterlockedAxes(int mask) {
  static const char* const kNames[] = {"travel", "slew", "boom", "hoist"};
  std::string out;
  for (int axis = 0; axis < 4; ++axis) {
    if ((mask & (1 << axis)) == 0) continue;
    if (!out.empty()) out += ", ";
    out += kNames[axis];
  }
  return out;
}

// The e-stop banner for a latch held by `pressers` (", "-joined, from physics): who holds it and
// what this station may do about it.
std::string EStopBanner(const std::string& pressers, const std::string& station, const std::string& reset_hint) {
  std::vector<std::string> ids;
  for (size_t start = 0; start <= pressers.size();) {
    const size_t comma = pressers.find(", ", start);
    const size_t end = comma == std::string::npos ? pressers.size() : comma;
    if (end > start) ids.push_back(pressers.substr(start, end - start));
    if (comma == std::string::npos) break;
    start = comma + 2;
  }
  const std::string by = pressers.empty() ? std::string("?") : pressers;
  const bool mine = std::find(ids.begin(), ids.end(), station) != ids.end();
  std::string text = "E-STOP latched by " + by + " - ";
  if (!mine) return text + "only " + by + " or the instructor can reset it";
  if (ids.size() == 1) return text + reset_hint;
  return text + reset_hint + " your press; the others' presses hold it until they reset theirs";
}

}  // namespace

namespace {

// The LMI's and the tandem rule's banners of a crane, live and in a replay.
void AddLmiBanners(const crane_msgs::lcmt_crane_state& own, std::vector<Banner>* danger,
                   std::vector<Banner>* warning) {
  if (own.lmi_state == 2) {
    danger->push_back({Level::kDanger, "LMI LIMIT - blocked: " + BlockedMotions(own.lmi_blocked_mask)});
  } else if (own.lmi_state == 1) {
    warning->push_back({Level::kWarning, "LMI warning - above 90 % of the rated capacity"});
  }
  if (!own.tandem_ok) {
    warning->push_back({Level::kWarning, "TANDEM derating exceeded (1.2 x hook load over the chart)"});
  }
}

}  // namespace

void ConsoleModel::AddWorldBanners(std::vector<Banner>* danger, std::vector<Banner>* info) const {
  if (has_world_ && own_crane() == nullptr) {
    char text[64];
    std::snprintf(text, sizeof text, "crane %d is not in the world state", own_crane_);
    danger->push_back({Level::kDanger, text});
  }
  if (has_world_ && world_.run_state == 3) {
    danger->push_back({Level::kDanger, "SIMULATION STOPPED by the numerical guard"});
  } else if (has_world_ && world_.run_state == 2) {
    info->push_back({Level::kInfo, "Session finished"});
  } else if (has_world_ && world_.run_state == 1) {
    info->push_back({Level::kInfo, "Session paused by the instructor"});
  }
}

std::vector<Banner> ConsoleModel::ReplayBanners(int64_t now_us) const {
  Banner replay{Level::kInfo, "", true};
  char text[256];
  const double sim_s = static_cast<double>(world_.utime) * 1e-6;
  if (link_ == LinkState::kWaiting) {
    replay.text = "REPLAY - waiting for rig-replay's first world state - read only: this console sends nothing";
  } else if (link_ == LinkState::kLost) {
    std::snprintf(text, sizeof text, "REPLAY - sim %.1f s - paused or ended: no world state for %.1f s", sim_s,
                  world_state_age_s(now_us));
    replay.text = text;
  } else {
    std::snprintf(text, sizeof text, "REPLAY - sim %.1f s - a recorded session, read only: this console sends nothing",
                  sim_s);
    replay.text = text;
  }
  std::vector<Banner> danger, warning, info;
  const crane_msgs::lcmt_crane_state* own = own_crane();
  AddWorldBanners(&danger, &info);
  if (own != nullptr) {
    if (own->control_state == 2) {
      danger.push_back({Level::kDanger, "E-STOP latched by " +
                                            (own->e_stop_station.empty() ? std::string("?") : own->e_stop_station)});
    }
    if (!own->owner_station.empty()) {
      info.push_back({Level::kInfo, "Crane driven by station '" + own->owner_station + "'"});
    }
    AddLmiBanners(*own, &danger, &warning);
  }
  std::vector<Banner> out{replay};
  for (auto* list : {&danger, &warning, &info}) out.insert(out.end(), list->begin(), list->end());
  return out;
}

std::vector<Banner> ConsoleModel::Banners(const LocalControls& local, int64_t now_us) const {
  if (replay_) return ReplayBanners(now_us);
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
  AddWorldBanners(&danger, &info);
  if (restarted_) {
    danger.push_back({Level::kDanger, std::string("PHYSICS RESTARTED - the world was reset, crane held: press ") +
                                          KeyNames::kClaim + " to claim it again"});
  }
  const std::string reset_hint = std::string("hold ") + KeyNames::kReset + " 1 s to reset";
  if (own != nullptr && own->control_state == 2) {
    danger.push_back({Level::kDanger, EStopBanner(own->e_stop_station, station_id_, reset_hint)});
  } else if (local.e_stop_unconfirmed) {
    danger.push_back({Level::kDanger, "E-STOP NOT ACCEPTED by physics - the crane is not stopped"});
  } else if (local.e_stop) {
    danger.push_back({Level::kDanger, "E-STOP pressed - " + reset_hint});
  }
  const bool others = owned_by_other();
  if (others) {
    warning.push_back({Level::kWarning, "Crane driven by station '" + own->owner_station +
                                            "' - this console's sticks are ignored"});
  } else if (own != nullptr && !local.claimed && !local.scripted) {
    warning.push_back({Level::kWarning, std::string("NOT CLAIMED - press ") + KeyNames::kClaim + " to claim " +
                                            own->name});
  } else if (own != nullptr) {
    switch (own->control_state) {
      case 1:
        warning.push_back({Level::kWarning, local.scripted
                                                ? "NOT ARMED - sticks to neutral to arm"
                                                : std::string("NOT ARMED - sticks to neutral, hold ") +
                                                      KeyNames::kDeadMan + " (dead-man) to arm"});
        break;
      case 3:
        warning.push_back({Level::kWarning, "HELD by the watchdog - this station's link was lost"});
        break;
      case 4:
        info.push_back({Level::kInfo, "Claim sent - waiting for physics"});
        break;
      case 5:
        if (!local.scripted) {
          info.push_back({Level::kInfo, std::string("Dead-man released - hold ") + KeyNames::kDeadMan +
                                            " to move the crane"});
        }
        break;
      default:
        break;
    }
    // Only the interlocked axes whose sticks are still over: the others clear by themselves
    // once the dead-man is gripped.
    const int to_neutral = own->interlock_mask & local.deflected_mask;
    if ((own->control_state == 0 || own->control_state == 5) && to_neutral != 0) {
      warning.push_back({Level::kWarning, "INTERLOCK - return " + InterlockedAxes(to_neutral) +
                                              " to neutral before it moves"});
    }
    AddLmiBanners(*own, &danger, &warning);
  }
  if (local.awaiting_neutral) {
    warning.push_back({Level::kWarning, "LINK RESTORED - return every stick to neutral"});
  }
  std::vector<Banner> out;
  for (auto* list : {&danger, &warning, &info}) out.insert(out.end(), list->begin(), list->end());
  return out;
}

}  // namespace rig::console
