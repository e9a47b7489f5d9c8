#include "render/log_player.h"

namespace rig::render {

bool LogPlayer::Open(const std::string& path, std::string* error) {
  path_ = path;
  log_ = std::make_unique<lcm::LogFile>(path, "r");
  ended_ = false;
  if (!log_->good()) {
    *error = "cannot open LCM log '" + path + "' for reading";
    log_.reset();
    return false;
  }
  return true;
}

bool LogPlayer::Rewind(std::string* error) { return Open(path_, error); }

bool LogPlayer::AdvanceTo(int64_t target_utime, SiteFeed* feed) {
  if (!log_) {
    return false;
  }
  while (!feed->states().has_state() || feed->states().latest_utime() < target_utime) {
    const lcm::LogEvent* event = log_->readNextEvent();
    if (!event) {
      ended_ = true;
      return false;
    }
    feed->OnPacket(event->channel, event->data, event->datalen);
  }
  return true;
}

bool LogPlayer::ReadUntilSceneComplete(SiteFeed* feed) {
  if (!log_) {
    return false;
  }
  while (!feed->scene().complete()) {
    const lcm::LogEvent* event = log_->readNextEvent();
    if (!event) {
      ended_ = true;
      return false;
    }
    feed->OnPacket(event->channel, event->data, event->datalen);
  }
  return true;
}

}  // namespace rig::render
