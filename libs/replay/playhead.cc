#include "replay/playhead.h"

#include <cmath>

namespace rig::replay {

void Playhead::Reset(int64_t log_us, int64_t wall_us) {
  *this = Playhead();
  MoveTo(log_us, wall_us);
}

void Playhead::Play(int64_t wall_us) {
  if (playing_) return;
  anchor_wall_us_ = wall_us;
  playing_ = true;
}

void Playhead::Pause(int64_t wall_us) {
  if (!playing_) return;
  anchor_log_us_ = Position(wall_us);
  anchor_wall_us_ = wall_us;
  playing_ = false;
}

bool Playhead::SetSpeed(double speed, int64_t wall_us) {
  if (!(speed >= kMinSpeed && speed <= kMaxSpeed)) return false;
  anchor_log_us_ = Position(wall_us);
  anchor_wall_us_ = wall_us;
  speed_ = speed;
  return true;
}

void Playhead::MoveTo(int64_t log_us, int64_t wall_us) {
  anchor_log_us_ = log_us;
  anchor_wall_us_ = wall_us;
}

bool Playhead::SetLoop(int64_t begin_log_us, int64_t end_log_us) {
  if (begin_log_us >= end_log_us) return false;
  looping_ = true;
  loop_begin_ = begin_log_us;
  loop_end_ = end_log_us;
  return true;
}

int64_t Playhead::Position(int64_t wall_us) const {
  if (!playing_) return anchor_log_us_;
  return anchor_log_us_ + std::llround(static_cast<double>(wall_us - anchor_wall_us_) * speed_);
}

}  // namespace rig::replay
