#include "replay/player.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "transport/channels.h"

namespace rig::replay {

bool Player::Open(const std::string& path, std::string* error) {
  if (!BuildIndex(path, &index_, error)) return false;
  log_ = std::make_unique<lcm::LogFile>(path, "r");
  if (!log_->good()) return *error = "cannot open '" + path + "' as an LCM log", false;
  Next();
  playhead_.Reset(index_.first_log_us, 0);
  handed_out_ = 0;
  return true;
}

bool Player::Passes(const std::string& channel) const {
  return channels_.empty() || std::find(channels_.begin(), channels_.end(), channel) != channels_.end();
}

void Player::ReadAt(int64_t offset) {
  fseeko(log_->getFilePtr(), static_cast<off_t>(offset), SEEK_SET);
  read_pos_ = offset;
  Next();
}

void Player::Next() {
  FILE* f = log_->getFilePtr();
  for (size_t hops = 0; hops <= index_.damage.size(); ++hops) {
    next_ = log_->readNextEvent();
    if (next_ != nullptr) {
      const int64_t end = static_cast<int64_t>(ftello(f));
      next_offset_ = end - kEventHeaderBytes - static_cast<int64_t>(next_->channel.size()) - next_->datalen;
      read_pos_ = end;
      return;
    }
    const DamagedSpan* d = index_.DamageFrom(read_pos_);
    if (d == nullptr || d->resume >= index_.file_bytes) return;
    fseeko(f, static_cast<off_t>(d->resume), SEEK_SET);
    read_pos_ = d->resume;
  }
}

void Player::HandOut(const Sink& sink) {
  if (Passes(next_->channel)) {
    sink(*next_);
    ++handed_out_;
  }
  Next();
}

bool Player::SetLoopSim(double begin_s, double end_s, std::string* error) {
  const StateEntry* begin = index_.StateForSim(std::llround(begin_s * 1e6));
  const StateEntry* end = index_.StateForSim(std::llround(end_s * 1e6));
  if (begin == nullptr) return *error = "sim time " + std::to_string(begin_s) + " s is never reached", false;
  // The loop ends where the state after the one showing end_s begins (that one is included).
  const bool last = end == nullptr || end == &index_.states.back();
  const int64_t end_log_us = last ? index_.last_log_us + 1 : (end + 1)->log_us;
  if (!playhead_.SetLoop(begin->log_us, end_log_us)) {
    return *error = "the loop must end after it begins", false;
  }
  return true;
}

int Player::Update(int64_t wall_us, const Sink& sink, int max_events) {
  int n = 0;
  const bool wrap = playhead_.PastLoopEnd(wall_us);
  const int64_t until = wrap ? playhead_.loop_end() - 1 : playhead_.Position(wall_us);
  while (next_ != nullptr && next_->timestamp <= until && n < max_events) {
    HandOut(sink);
    ++n;
  }
  if (wrap && n < max_events) SeekLog(playhead_.loop_begin(), wall_us, sink);
  return n;
}

void Player::GoTo(const StateEntry* state, int64_t position_log_us, int64_t wall_us, const Sink& sink) {
  left_loop_ = playhead_.looping() && (position_log_us < playhead_.loop_begin() || position_log_us >= playhead_.loop_end());
  if (left_loop_) playhead_.ClearLoop();  // a seek out of the loop ends it
  playhead_.MoveTo(position_log_us, wall_us);
  if (state == nullptr) {
    ReadAt(0);
    return;
  }
  {
    const StateEntry* lead = index_.StateAtLog(state->log_us - kSceneLeadUs);
    ReadAt(lead != nullptr ? lead->offset : 0);  // near the start: from the first event
    while (next_ != nullptr && next_->timestamp < state->log_us) {
      if (next_->channel == transport::kSceneDescriptionChannel && Passes(next_->channel)) {
        sink(*next_);
        ++handed_out_;
      }
      Next();
    }
  }
  ReadAt(state->offset);
  while (next_ != nullptr && next_->timestamp <= position_log_us) HandOut(sink);  // shown at once, paused or not
}

bool Player::SeekSim(double sim_s, int64_t wall_us, const Sink& sink, std::string* error) {
  const StateEntry* state = index_.StateForSim(std::llround(sim_s * 1e6));
  if (state == nullptr) {
    const double last = index_.states.empty() ? 0.0 : 1e-6 * static_cast<double>(index_.states.back().sim_us);
    char why[160];
    std::snprintf(why, sizeof(why), "sim time %.3f s is never reached (the log's last world state is at %.3f s)",
                  sim_s, last);
    return *error = why, false;
  }
  GoTo(state, state->log_us, wall_us, sink);
  return true;
}

void Player::SeekLog(int64_t log_us, int64_t wall_us, const Sink& sink) {
  const int64_t clamped = std::clamp(log_us, index_.first_log_us, index_.last_log_us);
  GoTo(index_.StateAtLog(clamped), clamped, wall_us, sink);
}

bool Player::StepMessage(int64_t wall_us, const Sink& sink) {
  playhead_.Pause(wall_us);
  const int64_t from = next_offset_;
  while (next_ != nullptr && !Passes(next_->channel)) Next();
  if (next_ == nullptr) {
    ReadAt(from);  // none left: stay where it was
    return false;
  }
  const int64_t t = std::max(next_->timestamp, playhead_.Position(wall_us));
  HandOut(sink);
  playhead_.MoveTo(t, wall_us);
  return true;
}

bool Player::StepWorldState(int64_t wall_us, const Sink& sink) {
  playhead_.Pause(wall_us);
  if (next_ == nullptr || !Passes(transport::kWorldStateChannel)) return false;
  if (index_.StateAtLog(index_.last_log_us) == nullptr ||
      index_.StateAtLog(index_.last_log_us)->offset < next_offset_) {
    return false;  // no world state left
  }
  while (next_ != nullptr) {
    const bool world = next_->channel == transport::kWorldStateChannel;
    const int64_t t = std::max(next_->timestamp, playhead_.Position(wall_us));
    HandOut(sink);
    playhead_.MoveTo(t, wall_us);
    if (world) return true;
  }
  return false;
}

int64_t Player::position_log_us(int64_t wall_us) const {
  return std::clamp(playhead_.Position(wall_us), index_.first_log_us, index_.last_log_us);
}

double Player::sim_s(int64_t wall_us) const {
  const StateEntry* s = index_.StateAtLog(position_log_us(wall_us));
  return s == nullptr ? 0.0 : 1e-6 * static_cast<double>(s->sim_us);
}

}  // namespace rig::replay
