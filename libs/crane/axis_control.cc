// Operator rates -> axis motion with speed, acceleration and end-stop limits (axis_control.h).
#include "crane/axis_control.h"

#include <algorithm>
#include <cmath>

namespace rig::crane {
namespace {

// Largest speed (axis units/s) that this step may use toward an end stop distance_m away so
// that the discrete integrator used by Step (v changes by at most accel * dt per step, then
// position += v * dt) can still stop exactly at the stop.
//
// Stopping from v takes the steps v, v - a dt, v - 2 a dt, ... (down to the last positive one),
// covering S(v) = dt * sum_k (v - k a dt), a continuous, increasing, piecewise-linear function of
// v whose knots are S(n a dt) = a dt^2 n (n + 1) / 2. This inverts S. Rejected: the continuous
// rule v = sqrt(2 a d), which overshoots by about v dt / 2 per stop and then needs the position
// clamp to hide it (a velocity jump to zero, i.e. an unbounded deceleration).
double StoppableSpeed(double distance_m, double accel, double dt_s) {
  if (!(distance_m > 0.0)) return 0.0;
  const double quantum = accel * dt_s * dt_s;  // a dt^2
  if (!(quantum > 0.0)) return distance_m / dt_s;
  const double n = std::floor((-1.0 + std::sqrt(1.0 + 8.0 * distance_m / quantum)) / 2.0);
  // Both neighbouring segments agree at a knot, so an n off by one from rounding is harmless.
  return distance_m / ((n + 1.0) * dt_s) + accel * dt_s * n / 2.0;
}

}  // namespace

double SanitizeRate(double value, CommandStats* stats) {
  if (!std::isfinite(value)) {
    if (stats != nullptr) ++stats->non_finite;
    return 0.0;
  }
  if (value > 1.0 || value < -1.0) {
    if (stats != nullptr) ++stats->clamped;
    return value > 1.0 ? 1.0 : -1.0;
  }
  return value;
}

std::array<double, kAxisCount> ToAxisRates(const OperatorCommand& command, CommandStats* stats) {
  std::array<double, kAxisCount> rates{};
  rates[kTravel] = SanitizeRate(command.travel_forward, stats);
  rates[kSlew] = SanitizeRate(command.slew_left, stats);
  // Boom up lowers theta3 (boom from vertical); hoist up shortens the rope.
  rates[kLuff] = -SanitizeRate(command.boom_up, stats);
  rates[kHoist] = -SanitizeRate(command.hoist_up, stats);
  return rates;
}

AxisController::AxisController(const std::array<AxisLimits, kAxisCount>& limits)
    : limits_(limits) {}

void AxisController::Step(JointState* state, const std::array<double, kAxisCount>& rate_fraction,
                          uint32_t blocked_mask, double dt_s) const {
  if (state == nullptr || !(dt_s > 0.0)) return;
  for (int axis = 0; axis < kAxisCount; ++axis) {
    const AxisLimits& limit = limits_[axis];
    double& position = state->position[axis];
    double& velocity = state->velocity[axis];

    const double rate = std::isfinite(rate_fraction[axis]) ? rate_fraction[axis] : 0.0;
    double target = rate * limit.max_speed;
    if (target > 0.0 && (blocked_mask & BlockBit(axis, +1)) != 0) target = 0.0;
    if (target < 0.0 && (blocked_mask & BlockBit(axis, -1)) != 0) target = 0.0;

    const double up_speed = StoppableSpeed(limit.max - position, limit.max_accel, dt_s);
    const double down_speed = StoppableSpeed(position - limit.min, limit.max_accel, dt_s);
    target = std::clamp(target, -down_speed, up_speed);

    const double max_change = limit.max_accel * dt_s;
    velocity += std::clamp(target - velocity, -max_change, max_change);
    position += velocity * dt_s;

    // Rounding, or a state set from outside (faster than the stop rule allows, or already past
    // a stop), can still carry the axis past a limit: the end stop wins.
    if (position > limit.max) {
      position = limit.max;
      velocity = std::min(velocity, 0.0);
    }
    if (position < limit.min) {
      position = limit.min;
      velocity = std::max(velocity, 0.0);
    }
  }
}

void AxisController::StopNow(JointState* state) {
  if (state == nullptr) return;
  state->velocity.fill(0.0);
}

}  // namespace rig::crane
