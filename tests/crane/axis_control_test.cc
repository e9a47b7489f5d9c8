// Axis controller: ramps, end stops, blocked directions, and operator command sanitising.
#include "crane/axis_control.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace rig::crane {
namespace {

constexpr double kDt_s = 0.01;
constexpr double kEps = 1e-9;  // rounding allowance on velocities and positions

// travel: wide range; slew: a short range so the stops are reached; luff/hoist: generic.
std::array<AxisLimits, kAxisCount> TestLimits() {
  std::array<AxisLimits, kAxisCount> limits{};
  limits[kTravel] = {-1000.0, 1000.0, 0.5, 0.25};  // m, m, m/s, m/s^2
  limits[kSlew] = {-1.0, 1.0, 0.1, 0.05};          // rad, rad, rad/s, rad/s^2
  limits[kLuff] = {0.1, 1.3, 0.02, 0.01};
  limits[kHoist] = {2.0, 80.0, 1.0, 0.5};
  return limits;
}

std::array<double, kAxisCount> Rate(int axis, double value) {
  std::array<double, kAxisCount> rates{};
  rates[axis] = value;
  return rates;
}

TEST(AxisControllerTest, RampsToFullSpeedInSpeedOverAccel) {
  const AxisController controller(TestLimits());
  const AxisLimits& limit = controller.limits()[kTravel];
  JointState state;
  double t_s = 0.0;
  while (state.velocity[kTravel] < limit.max_speed - kEps && t_s < 100.0) {
    const double before = state.velocity[kTravel];
    controller.Step(&state, Rate(kTravel, 1.0), 0, kDt_s);
    EXPECT_LE(state.velocity[kTravel] - before, limit.max_accel * kDt_s + kEps);
    t_s += kDt_s;
  }
  const double ramp_s = limit.max_speed / limit.max_accel;  // 2 s
  EXPECT_NEAR(t_s, ramp_s, kDt_s + kEps);
  // Semi-implicit Euler: v^2 / 2a plus half a step at each speed, within one step of travel.
  const double ramp_distance_m = limit.max_speed * limit.max_speed / (2 * limit.max_accel);
  EXPECT_NEAR(state.position[kTravel], ramp_distance_m, limit.max_speed * kDt_s);

  const double start_m = state.position[kTravel];
  for (int i = 0; i < 1000; ++i) controller.Step(&state, Rate(kTravel, 1.0), 0, kDt_s);
  EXPECT_NEAR(state.velocity[kTravel], limit.max_speed, kEps);
  EXPECT_NEAR(state.position[kTravel] - start_m, limit.max_speed * 10.0, 1e-6);
  // Other axes untouched.
  EXPECT_EQ(state.position[kSlew], 0.0);
  EXPECT_EQ(state.velocity[kHoist], 0.0);
}

TEST(AxisControllerTest, HalfRateGivesHalfSpeed) {
  const AxisController controller(TestLimits());
  JointState state;
  state.position[kHoist] = 10.0;
  for (int i = 0; i < 500; ++i) controller.Step(&state, Rate(kHoist, -0.5), 0, kDt_s);
  EXPECT_NEAR(state.velocity[kHoist], -0.5 * controller.limits()[kHoist].max_speed, kEps);
}

// Full speed into each end stop: never past it, never decelerating harder than max_accel,
// and at rest on the stop at the end.
TEST(AxisControllerTest, StopsAtLimitsWithoutOvershoot) {
  const AxisController controller(TestLimits());
  for (int direction : {+1, -1}) {
    SCOPED_TRACE(direction);
    const AxisLimits& limit = controller.limits()[kSlew];
    JointState state;
    double max_decel = 0.0;
    for (int i = 0; i < 6000; ++i) {
      const double before = state.velocity[kSlew];
      controller.Step(&state, Rate(kSlew, direction), 0, kDt_s);
      ASSERT_LE(state.position[kSlew], limit.max);
      ASSERT_GE(state.position[kSlew], limit.min);
      ASSERT_LE(std::abs(state.velocity[kSlew]), limit.max_speed + kEps);
      max_decel = std::max(max_decel, std::abs(state.velocity[kSlew] - before) / kDt_s);
    }
    EXPECT_LE(max_decel, limit.max_accel + 1e-6);
    EXPECT_NEAR(state.position[kSlew], direction > 0 ? limit.max : limit.min, 1e-9);
    EXPECT_NEAR(state.velocity[kSlew], 0.0, kEps);
  }
}

// A state faster than the stop rule allows (set from outside) is held at the stop by the clamp.
TEST(AxisControllerTest, ClampsWhenTooFastToStop) {
  const AxisController controller(TestLimits());
  const AxisLimits& limit = controller.limits()[kHoist];
  JointState state;
  state.position[kHoist] = limit.max - 0.001;
  state.velocity[kHoist] = limit.max_speed;
  for (int i = 0; i < 100; ++i) {
    controller.Step(&state, Rate(kHoist, 1.0), 0, kDt_s);
    ASSERT_LE(state.position[kHoist], limit.max);
    ASSERT_LE(state.velocity[kHoist], limit.max_speed + kEps);
  }
  EXPECT_EQ(state.position[kHoist], limit.max);
  EXPECT_NEAR(state.velocity[kHoist], 0.0, kEps);
  // Moving away from the stop is allowed.
  for (int i = 0; i < 10; ++i) controller.Step(&state, Rate(kHoist, -1.0), 0, kDt_s);
  EXPECT_LT(state.position[kHoist], limit.max);
  EXPECT_LT(state.velocity[kHoist], 0.0);
}

TEST(AxisControllerTest, BlockedDirectionDeceleratesAtMaxAccel) {
  const AxisController controller(TestLimits());
  const AxisLimits& limit = controller.limits()[kTravel];
  JointState state;
  state.velocity[kTravel] = limit.max_speed;
  const uint32_t blocked = BlockBit(kTravel, +1);
  int steps = 0;
  while (state.velocity[kTravel] > 0.0 && steps < 10000) {
    const double before = state.velocity[kTravel];
    controller.Step(&state, Rate(kTravel, 1.0), blocked, kDt_s);
    EXPECT_NEAR(before - state.velocity[kTravel], std::min(before, limit.max_accel * kDt_s), kEps);
    ++steps;
  }
  EXPECT_NEAR(steps * kDt_s, limit.max_speed / limit.max_accel, kDt_s + kEps);
  EXPECT_EQ(state.velocity[kTravel], 0.0);
  // Still commanded forward: stays at rest.
  const double stopped_at_m = state.position[kTravel];
  for (int i = 0; i < 100; ++i) controller.Step(&state, Rate(kTravel, 1.0), blocked, kDt_s);
  EXPECT_EQ(state.position[kTravel], stopped_at_m);
  // The opposite direction is still allowed.
  for (int i = 0; i < 100; ++i) controller.Step(&state, Rate(kTravel, -1.0), blocked, kDt_s);
  EXPECT_NEAR(state.velocity[kTravel], -100 * limit.max_accel * kDt_s, kEps);
  EXPECT_LT(state.position[kTravel], stopped_at_m);
}

TEST(AxisControllerTest, BlockOnOtherDirectionOrAxisHasNoEffect) {
  const AxisController controller(TestLimits());
  JointState free_state, masked_state;
  free_state.position[kLuff] = masked_state.position[kLuff] = 0.5;
  const uint32_t mask = BlockBit(kLuff, -1) | BlockBit(kSlew, +1) | BlockBit(kHoist, -1);
  for (int i = 0; i < 300; ++i) {
    controller.Step(&free_state, Rate(kLuff, 1.0), 0, kDt_s);
    controller.Step(&masked_state, Rate(kLuff, 1.0), mask, kDt_s);
  }
  EXPECT_EQ(free_state.position, masked_state.position);
  EXPECT_EQ(free_state.velocity, masked_state.velocity);
  EXPECT_GT(masked_state.velocity[kLuff], 0.0);
}

TEST(AxisControllerTest, ZeroRateCoastsToRestAtMaxAccel) {
  const AxisController controller(TestLimits());
  const AxisLimits& limit = controller.limits()[kHoist];
  JointState state;
  state.position[kHoist] = 40.0;
  state.velocity[kHoist] = -limit.max_speed;
  for (int i = 0; i < 100; ++i) controller.Step(&state, {}, 0, kDt_s);
  EXPECT_NEAR(state.velocity[kHoist], -limit.max_speed + 100 * limit.max_accel * kDt_s, kEps);
  for (int i = 0; i < 200; ++i) controller.Step(&state, {}, 0, kDt_s);
  EXPECT_EQ(state.velocity[kHoist], 0.0);
  // Stopping distance from v at a: v^2 / 2a (within one step of travel).
  EXPECT_NEAR(40.0 - state.position[kHoist], 1.0, limit.max_speed * kDt_s);
}

TEST(AxisControllerTest, StopNowZeroesVelocitiesOnly) {
  JointState state;
  state.position = {1.0, 2.0, 0.3, 4.0};
  state.velocity = {0.5, -0.1, 0.02, 1.0};
  AxisController::StopNow(&state);
  EXPECT_EQ(state.velocity, (std::array<double, kAxisCount>{}));
  EXPECT_EQ(state.position, (std::array<double, kAxisCount>{1.0, 2.0, 0.3, 4.0}));
}

TEST(AxisControllerTest, NonPositiveDtChangesNothing) {
  const AxisController controller(TestLimits());
  JointState state;
  state.position[kHoist] = 10.0;
  state.velocity[kHoist] = 0.5;
  const JointState before = state;
  controller.Step(&state, Rate(kHoist, 1.0), 0, 0.0);
  controller.Step(&state, Rate(kHoist, 1.0), 0, -kDt_s);
  EXPECT_EQ(state.position, before.position);
  EXPECT_EQ(state.velocity, before.velocity);
}

TEST(SanitizeRateTest, ReplacesNonFiniteAndClamps) {
  CommandStats stats;
  EXPECT_EQ(SanitizeRate(0.25, &stats), 0.25);
  EXPECT_EQ(SanitizeRate(-1.0, &stats), -1.0);
  EXPECT_EQ(SanitizeRate(1.0, &stats), 1.0);
  EXPECT_EQ(stats.non_finite, 0);
  EXPECT_EQ(stats.clamped, 0);
  EXPECT_EQ(SanitizeRate(std::numeric_limits<double>::quiet_NaN(), &stats), 0.0);
  EXPECT_EQ(SanitizeRate(std::numeric_limits<double>::infinity(), &stats), 0.0);
  EXPECT_EQ(SanitizeRate(-std::numeric_limits<double>::infinity(), &stats), 0.0);
  EXPECT_EQ(stats.non_finite, 3);
  EXPECT_EQ(stats.clamped, 0);
  EXPECT_EQ(SanitizeRate(1.5, &stats), 1.0);
  EXPECT_EQ(SanitizeRate(-7.0, &stats), -1.0);
  EXPECT_EQ(stats.clamped, 2);
  EXPECT_EQ(stats.non_finite, 3);
  EXPECT_EQ(SanitizeRate(3.0, nullptr), 1.0);  // stats optional
}

TEST(ToAxisRatesTest, MapsOperatorSenseToAxisSense) {
  OperatorCommand command;
  command.travel_forward = 0.5;
  command.slew_left = -0.25;
  command.boom_up = 0.75;
  command.hoist_up = 1.0;
  CommandStats stats;
  const std::array<double, kAxisCount> rates = ToAxisRates(command, &stats);
  EXPECT_EQ(rates[kTravel], 0.5);
  EXPECT_EQ(rates[kSlew], -0.25);
  EXPECT_EQ(rates[kLuff], -0.75);  // boom up = theta3 decreasing
  EXPECT_EQ(rates[kHoist], -1.0);  // hoist up = rope shorter
  EXPECT_EQ(stats.non_finite, 0);
  EXPECT_EQ(stats.clamped, 0);
}

TEST(ToAxisRatesTest, SanitisesEveryField) {
  OperatorCommand command;
  command.travel_forward = std::numeric_limits<double>::quiet_NaN();
  command.slew_left = 2.0;
  command.boom_up = -std::numeric_limits<double>::infinity();
  command.hoist_up = -3.0;
  CommandStats stats;
  const std::array<double, kAxisCount> rates = ToAxisRates(command, &stats);
  EXPECT_EQ(rates[kTravel], 0.0);
  EXPECT_EQ(rates[kSlew], 1.0);
  EXPECT_EQ(rates[kLuff], 0.0);
  EXPECT_EQ(rates[kHoist], 1.0);
  EXPECT_EQ(stats.non_finite, 2);
  EXPECT_EQ(stats.clamped, 2);
  EXPECT_NO_THROW(ToAxisRates(command, nullptr));
}

}  // namespace
}  // namespace rig::crane
