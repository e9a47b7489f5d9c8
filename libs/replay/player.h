// rig-replay's engine: reads a recorded session through LCM's eventlog API and hands every event
// the playhead has reached to a sink (rig-replay: an LCM publisher on the replay URL; tests: a
// recorder), in file order, each once per pass. Seeking goes to the exact byte offset the index
// holds for a world state (lcm_eventlog's own seekToTimestamp bisects on bytes and resynchronises
// on the magic word, so it lands near the timestamp, not on it), and first hands out the
// scene_description chunks of the second before the target, so that a consumer that joins there
// draws the site at once. The recorded bytes go out unchanged: signed envelopes stay signed.
#pragma once

#include <cstdint>
#include <functional>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <string>
#include <vector>

#include "replay/log_index.h"
#include "replay/playhead.h"

namespace rig::replay {

using Sink = std::function<void(const lcm::LogEvent&)>;

class Player {
 public:
  static constexpr int64_t kSceneLeadUs = 1500000;  // scene chunks cycle once a second

  // Indexes the log and stands paused at its first event. False with *error if it cannot be read.
  bool Open(const std::string& path, std::string* error);
  const LogIndex& index() const { return index_; }
  const Playhead& playhead() const { return playhead_; }

  // Only these channels are handed out (empty: all).
  void set_channels(std::vector<std::string> channels) { channels_ = std::move(channels); }
  const std::vector<std::string>& channels() const { return channels_; }
  bool Passes(const std::string& channel) const;

  void Play(int64_t wall_us) { playhead_.Play(wall_us); }
  void Pause(int64_t wall_us) { playhead_.Pause(wall_us); }
  bool SetSpeed(double speed, int64_t wall_us) { return playhead_.SetSpeed(speed, wall_us); }
  // Loops from the state that shows sim begin_s to the one that shows end_s, both included (the
  // first stretch that reaches them). False with *error if the range is empty or not in the log.
  bool SetLoopSim(double begin_s, double end_s, std::string* error);
  void ClearLoop() { playhead_.ClearLoop(); }

  // Hands out what the playhead has reached by wall_us, at most max_events (the rest next
  // time); at a loop's end, goes back to its start. Returns the number handed out.
  int Update(int64_t wall_us, const Sink& sink, int max_events = 20000);
  // Goes to the world state that shows sim time sim_s (LogIndex::StateForSim) and hands it out at
  // once, after the scene; playing or paused as before. False with *error if the log never reaches it.
  bool SeekSim(double sim_s, int64_t wall_us, const Sink& sink, std::string* error);
  // Goes to log time log_us (a timeline position): from the newest world state before it.
  void SeekLog(int64_t log_us, int64_t wall_us, const Sink& sink);
  // Paused: hands out the next event that passes the filter. False (nothing consumed) if none is
  // left.
  bool StepMessage(int64_t wall_us, const Sink& sink);
  // Paused: hands out events up to and including the next world state. False (nothing consumed)
  // if none is left or the filter leaves world states out.
  bool StepWorldState(int64_t wall_us, const Sink& sink);

  bool at_end() const { return next_ == nullptr; }
  // True if the last seek went outside the loop and so ended it.
  bool left_loop() const { return left_loop_; }
  int64_t handed_out() const { return handed_out_; }
  // Log time of the playhead, clamped to the log; sim time of the newest state at or before it.
  int64_t position_log_us(int64_t wall_us) const;
  double sim_s(int64_t wall_us) const;

 private:
  // Moves the file to `offset` and reads the event there.
  void ReadAt(int64_t offset);
  // Reads the next event, stepping over damaged spans (the index's) as it meets them.
  void Next();
  void HandOut(const Sink& sink);
  // To the state entry (or the file's start with null), the scene of the second before it first.
  void GoTo(const StateEntry* state, int64_t position_log_us, int64_t wall_us, const Sink& sink);

  LogIndex index_;
  Playhead playhead_;
  std::unique_ptr<lcm::LogFile> log_;
  const lcm::LogEvent* next_ = nullptr;  // read, not yet handed out
  int64_t next_offset_ = 0;               // where next_ begins in the file
  int64_t read_pos_ = 0;                  // where the following read begins
  std::vector<std::string> channels_;
  int64_t handed_out_ = 0;
  bool left_loop_ = false;
};

}  // namespace rig::replay
