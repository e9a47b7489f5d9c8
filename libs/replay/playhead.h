// Where a replay stands in the log: log time (lcm-logger's timestamps, microseconds) advances
// with the wall clock times the speed while playing and stands still while paused; a loop range
// sends it back to the range's start once it reaches the end. Pure logic on the clock readings it
// is given, so tests drive it with their own clock.
#pragma once

#include <cstdint>

namespace rig::replay {

class Playhead {
 public:
  static constexpr double kMinSpeed = 0.1;
  static constexpr double kMaxSpeed = 10.0;

  // At log_us, paused, speed 1, no loop.
  void Reset(int64_t log_us, int64_t wall_us);

  void Play(int64_t wall_us);
  void Pause(int64_t wall_us);
  // False (speed unchanged) outside [kMinSpeed, kMaxSpeed].
  bool SetSpeed(double speed, int64_t wall_us);
  void MoveTo(int64_t log_us, int64_t wall_us);
  // False (no loop) unless begin < end.
  bool SetLoop(int64_t begin_log_us, int64_t end_log_us);
  void ClearLoop() { looping_ = false; }

  // Log time at wall_us.
  int64_t Position(int64_t wall_us) const;
  // With a loop: true once Position(wall_us) has reached the loop's end (the caller then moves
  // to loop_begin(), handing out nothing past the end).
  bool PastLoopEnd(int64_t wall_us) const { return looping_ && Position(wall_us) >= loop_end_; }

  bool playing() const { return playing_; }
  double speed() const { return speed_; }
  bool looping() const { return looping_; }
  int64_t loop_begin() const { return loop_begin_; }
  int64_t loop_end() const { return loop_end_; }

 private:
  // Position() = anchor_log_us_ + (wall_us - anchor_wall_us_) * speed_ while playing.
  int64_t anchor_log_us_ = 0;
  int64_t anchor_wall_us_ = 0;
  bool playing_ = false;
  double speed_ = 1.0;
  bool looping_ = false;
  int64_t loop_begin_ = 0, loop_end_ = 0;
};

}  // namespace rig::replay
