// Plays an lcm-logger file into a SiteFeed by simulation time (the world states' utime), not
// by the log's wall-clock timestamps: a replay shows the sim as it ran, whatever the recording
// host did. Reads sequentially; nothing is loaded ahead beyond the next world state.
#pragma once

#include <cstdint>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <string>

#include "render/site_feed.h"

namespace rig::render {

class LogPlayer {
 public:
  // False with *error if the file cannot be opened as an LCM log.
  bool Open(const std::string& path, std::string* error);
  // Back to the first event (the feed's states should be Reset by the caller).
  bool Rewind(std::string* error);

  // Feeds events until the newest world state in feed is at or past target_utime, or the log
  // ends. Returns false once the log has ended.
  bool AdvanceTo(int64_t target_utime, SiteFeed* feed);
  // Feeds events until the scene is complete or the log ends. False if it ended first.
  bool ReadUntilSceneComplete(SiteFeed* feed);

  bool ended() const { return ended_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::unique_ptr<lcm::LogFile> log_;
  bool ended_ = false;
};

}  // namespace rig::render
