// Operator commands as rates per axis with acceleration limits, as real crane joysticks are.
#pragma once

#include <array>
#include <cstdint>

#include "crane/crane_params.h"

namespace rig::crane {

// One crane's stick positions in the operator's sense, each -1..1 of the axis's max speed.
struct OperatorCommand {
  double travel_forward = 0.0;  // + = along the track heading
  double slew_left = 0.0;       // + = counter-clockwise from above
  double boom_up = 0.0;         // + = boom raised (theta3 decreases, radius shrinks)
  double hoist_up = 0.0;        // + = hook raised (rope length decreases)
};

// The sticks as an array in crane::Axis order (travel, slew, luff, hoist), operator sense, as given
// (not sanitised): for comparing two commands axis by axis.
inline std::array<double, kAxisCount> SticksOf(const OperatorCommand& c) {
  return {c.travel_forward, c.slew_left, c.boom_up, c.hoist_up};
}

// Counts of inputs that were not usable as given.
struct CommandStats {
  int64_t non_finite = 0;  // NaN or infinite values replaced by 0
  int64_t clamped = 0;     // finite values outside -1..1 clamped
};

// Finite and clamped to -1..1; NaN/inf become 0. Updates stats (may be null).
double SanitizeRate(double value, CommandStats* stats);

// Sanitises every field, then maps operator sense to axis sense:
// travel +, slew +, luff = -boom_up, hoist = -hoist_up. Result indexed by Axis, -1..1.
std::array<double, kAxisCount> ToAxisRates(const OperatorCommand& command, CommandStats* stats);

// Drives the four axes of one crane. Stateless apart from the limits it copies.
class AxisController {
 public:
  explicit AxisController(const std::array<AxisLimits, kAxisCount>& limits);

  // Advances state by dt_s. rate_fraction (axis sense, -1..1, assumed sanitised) times max_speed
  // is the target velocity; a direction whose BlockBit is set in blocked_mask has target 0.
  // Velocity moves toward the target by at most max_accel * dt_s; the axis decelerates so it
  // stops at min/max (never passes them). Position integrates the new velocity.
  void Step(JointState* state, const std::array<double, kAxisCount>& rate_fraction,
            uint32_t blocked_mask, double dt_s) const;

  // E-stop / brake: all velocities to zero at once.
  static void StopNow(JointState* state);

  const std::array<AxisLimits, kAxisCount>& limits() const { return limits_; }

 private:
  std::array<AxisLimits, kAxisCount> limits_;
};

}  // namespace rig::crane
