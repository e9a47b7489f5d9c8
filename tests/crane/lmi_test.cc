// Load moment indicator: thresholds, blocked motions for plumb and off-plumb ropes, tandem check.
#include "crane/lmi.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "crane/kinematics.h"

namespace rig::crane {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRope_m = 20.0;  // hook 20 m below the tip in every case

CraneParams TestParams() {
  CraneParams params;
  params.geometry.x0_m = 10.0;
  params.geometry.y0_m = -4.0;
  params.geometry.z0_m = 0.0;
  params.geometry.theta1_rad = 0.3;
  params.geometry.d1_m = 3.0;
  params.geometry.a2_m = 1.5;
  params.geometry.d3_m = 0.0;
  params.geometry.d4_m = 60.0;
  params.load_chart = {{5.0, 100000.0}, {20.0, 50000.0}, {35.0, 20000.0}, {50.0, 8000.0}};
  params.lmi_warn_fraction = 0.9;
  params.lmi_block_fraction = 1.0;
  params.tandem_factor = 1.2;
  return params;
}

// luff 0.5 rad: radius 60 sin 0.5 - 1.5 = 27.27 m, tip 55.7 m up (higher than the radius, which
// decides the sign of the side-pull terms below).
std::array<double, kAxisCount> TestJoints(double slew_rad = 1.0) {
  return {2.0, slew_rad, 0.5, kRope_m};
}

struct Fixture {
  CraneParams params = TestParams();
  LoadChart chart{params.load_chart};
  std::array<double, kAxisCount> joints = TestJoints();
  BoomPose pose = ComputeBoomPose(params.geometry, joints);
  double rated_n = chart.CapacityKg(pose.working_radius_m) * kStandardGravity_m_s2;
  Eigen::Vector3d plumb_hook = pose.tip_world_m - Eigen::Vector3d(0, 0, kRope_m);

  // Unit horizontal vectors at the tip: outward from the slew axis; tip motion for slew +.
  Eigen::Vector3d Outward() const {
    Eigen::Vector3d r = pose.tip_world_m - pose.slew_axis_world_m;
    r.z() = 0;
    return r.normalized();
  }
  Eigen::Vector3d SlewPlusMotion() const { return Eigen::Vector3d::UnitZ().cross(Outward()); }
  LmiReading At(double pct, const Eigen::Vector3d& hook) const {
    return EvaluateLmi(params, chart, joints, pct / 100.0 * rated_n, hook);
  }
};

bool Blocked(const LmiReading& reading, int axis, int direction) {
  return (reading.blocked_mask & BlockBit(axis, direction)) != 0;
}

TEST(LmiTest, RatedCapacityFromChartAtWorkingRadius) {
  const Fixture f;
  const double radius_m = 60.0 * std::sin(0.5) - 1.5;
  ASSERT_NEAR(f.pose.working_radius_m, radius_m, 1e-9);
  const double capacity_kg = 50000.0 + (radius_m - 20.0) / 15.0 * (20000.0 - 50000.0);
  const LmiReading reading = f.At(50.0, f.plumb_hook);
  EXPECT_NEAR(reading.rated_capacity_n, capacity_kg * kStandardGravity_m_s2, 1e-6);
  EXPECT_NEAR(reading.capacity_pct, 50.0, 1e-9);
  // Custom gravity scales the rating.
  const LmiReading moon = EvaluateLmi(f.params, f.chart, f.joints, 1000.0, f.plumb_hook, 1.62);
  EXPECT_NEAR(moon.rated_capacity_n, capacity_kg * 1.62, 1e-6);
}

TEST(LmiTest, BelowWarningNothingBlocked) {
  const Fixture f;
  for (double pct : {0.0, 50.0, 89.9}) {
    SCOPED_TRACE(pct);
    const LmiReading reading = f.At(pct, f.plumb_hook);
    EXPECT_EQ(reading.state, LmiState::kOk);
    EXPECT_EQ(reading.blocked_mask, 0u);
  }
}

TEST(LmiTest, WarningBandNothingBlocked) {
  const Fixture f;
  for (double pct : {90.0, 95.0, 99.9}) {
    SCOPED_TRACE(pct);
    const LmiReading reading = f.At(pct, f.plumb_hook);
    EXPECT_EQ(reading.state, LmiState::kWarning);
    EXPECT_EQ(reading.blocked_mask, 0u);
  }
}

TEST(LmiTest, CustomFractionsMoveTheThresholds) {
  Fixture f;
  f.params.lmi_warn_fraction = 0.5;
  f.params.lmi_block_fraction = 0.8;
  EXPECT_EQ(f.At(45.0, f.plumb_hook).state, LmiState::kOk);
  EXPECT_EQ(f.At(55.0, f.plumb_hook).state, LmiState::kWarning);
  EXPECT_EQ(f.At(85.0, f.plumb_hook).state, LmiState::kBlocking);
}

TEST(LmiTest, OverloadBlocksHoistUpAndBoomDownOnly) {
  const Fixture f;
  for (double pct : {100.0, 120.0, 300.0}) {
    SCOPED_TRACE(pct);
    const LmiReading reading = f.At(pct, f.plumb_hook);
    EXPECT_EQ(reading.state, LmiState::kBlocking);
    EXPECT_TRUE(Blocked(reading, kHoist, -1)) << "hoist up (rope shorter)";
    EXPECT_TRUE(Blocked(reading, kLuff, +1)) << "boom down";
    EXPECT_FALSE(Blocked(reading, kHoist, +1)) << "lowering stays allowed";
    EXPECT_FALSE(Blocked(reading, kLuff, -1)) << "boom up stays allowed";
  }
}

// A plumb rope: a small slew either way tilts the rope equally, the moment is stationary.
TEST(LmiTest, PlumbRopeSlewNotBlocked) {
  const Fixture f;
  const LmiReading reading = f.At(110.0, f.plumb_hook);
  ASSERT_EQ(reading.state, LmiState::kBlocking);
  EXPECT_FALSE(Blocked(reading, kSlew, +1));
  EXPECT_FALSE(Blocked(reading, kSlew, -1));
}

// Hook off to one side of the tip: slewing toward it straightens the rope (allowed), slewing
// away pulls the rope further off plumb and raises the overturning moment (blocked).
TEST(LmiTest, SideloadedRopeBlocksSlewAwayFromHook) {
  const Fixture f;
  for (int side : {+1, -1}) {
    for (double offset_m : {0.05, 2.0}) {
      SCOPED_TRACE(::testing::Message() << "side " << side << " offset " << offset_m);
      const Eigen::Vector3d hook = f.plumb_hook + side * offset_m * f.SlewPlusMotion();
      const LmiReading reading = f.At(105.0, hook);
      EXPECT_FALSE(Blocked(reading, kSlew, side)) << "toward the hook";
      EXPECT_TRUE(Blocked(reading, kSlew, -side)) << "away from the hook";
      EXPECT_TRUE(Blocked(reading, kHoist, -1));
      EXPECT_TRUE(Blocked(reading, kLuff, +1));
    }
  }
}

// Hook beyond the tip (outward): travelling toward it is allowed, away blocked. The boom is
// slewed along the heading (slew = pi: boom points along +heading) or against it (slew = 0).
TEST(LmiTest, OutwardRopeBlocksTravelAwayFromHook) {
  for (double slew : {kPi, 0.0}) {
    SCOPED_TRACE(::testing::Message() << "slew " << slew);
    Fixture f;
    f.joints = TestJoints(slew);
    f.pose = ComputeBoomPose(f.params.geometry, f.joints);
    f.plumb_hook = f.pose.tip_world_m - Eigen::Vector3d(0, 0, kRope_m);
    const Eigen::Vector3d heading(std::cos(f.params.geometry.theta1_rad),
                                  std::sin(f.params.geometry.theta1_rad), 0.0);
    const int toward = f.Outward().dot(heading) > 0 ? +1 : -1;
    ASSERT_NEAR(std::abs(f.Outward().dot(heading)), 1.0, 1e-12);
    const LmiReading reading = f.At(100.0, f.plumb_hook + 1.5 * f.Outward());
    EXPECT_FALSE(Blocked(reading, kTravel, toward)) << "toward the hook";
    EXPECT_TRUE(Blocked(reading, kTravel, -toward)) << "away from the hook";
  }
}

// With a plumb rope, travelling inward (tip moves back, rope pulls outward) raises the moment.
TEST(LmiTest, PlumbRopeBlocksTravelThatDragsTheLoad) {
  Fixture f;
  f.joints = TestJoints(kPi);  // boom along +heading
  f.pose = ComputeBoomPose(f.params.geometry, f.joints);
  f.plumb_hook = f.pose.tip_world_m - Eigen::Vector3d(0, 0, kRope_m);
  const LmiReading reading = f.At(100.0, f.plumb_hook);
  EXPECT_FALSE(Blocked(reading, kTravel, +1));
  EXPECT_TRUE(Blocked(reading, kTravel, -1));
}

TEST(LmiTest, BeyondChartIsBlocking) {
  Fixture f;
  f.joints[kLuff] = 1.3;  // radius 56.3 m > 50 m
  f.pose = ComputeBoomPose(f.params.geometry, f.joints);
  const LmiReading reading = EvaluateLmi(f.params, f.chart, f.joints, 1000.0,
                                         f.pose.tip_world_m - Eigen::Vector3d(0, 0, 5));
  EXPECT_EQ(reading.rated_capacity_n, 0.0);
  EXPECT_EQ(reading.capacity_pct, 1e9);
  EXPECT_EQ(reading.state, LmiState::kBlocking);
  EXPECT_TRUE(Blocked(reading, kLuff, +1));
  EXPECT_FALSE(reading.tandem_ok);
}

TEST(LmiTest, NonFiniteLoadFailsSafe) {
  const Fixture f;
  const LmiReading reading = EvaluateLmi(f.params, f.chart, f.joints,
                                         std::numeric_limits<double>::quiet_NaN(), f.plumb_hook);
  EXPECT_EQ(reading.state, LmiState::kBlocking);
  EXPECT_FALSE(reading.tandem_ok);
  for (int axis : {kTravel, kSlew}) {
    EXPECT_TRUE(Blocked(reading, axis, +1)) << AxisName(axis);
    EXPECT_TRUE(Blocked(reading, axis, -1)) << AxisName(axis);
  }
}

TEST(LmiTest, TandemCheckUsesFactor) {
  const Fixture f;
  EXPECT_TRUE(f.At(0.0, f.plumb_hook).tandem_ok);
  EXPECT_TRUE(f.At(80.0, f.plumb_hook).tandem_ok);   // 1.2 * 0.80 = 0.96
  EXPECT_FALSE(f.At(85.0, f.plumb_hook).tandem_ok);  // 1.2 * 0.85 = 1.02
  EXPECT_FALSE(f.At(100.0, f.plumb_hook).tandem_ok);
  Fixture single = f;
  single.params.tandem_factor = 1.0;
  EXPECT_TRUE(single.At(99.0, f.plumb_hook).tandem_ok);
}

TEST(LoadMomentTest, PlumbRopeIsLoadTimesRadius) {
  const Fixture f;
  const double load_n = 2e5;
  EXPECT_NEAR(LoadMoment(f.params.geometry, f.joints, load_n, f.plumb_hook),
              load_n * f.pose.working_radius_m, 1e-6);
  EXPECT_NEAR(f.At(50.0, f.plumb_hook).load_moment_n_m, 0.5 * f.rated_n * f.pose.working_radius_m,
              1e-6);
}

// Rope tilted by phi in the vertical plane of the boom: T (R cos phi + h sin phi) outward,
// T (R cos phi - h sin phi) inward, with h the tip height above the slew axis foot.
TEST(LoadMomentTest, TiltedRopeClosedForm) {
  const Fixture f;
  const double load_n = 2e5;
  const double radius_m = f.pose.working_radius_m;
  const double height_m = f.pose.tip_world_m.z() - f.pose.slew_axis_world_m.z();
  const double phi = std::atan2(3.0, kRope_m);
  const double outward =
      LoadMoment(f.params.geometry, f.joints, load_n, f.plumb_hook + 3.0 * f.Outward());
  const double inward =
      LoadMoment(f.params.geometry, f.joints, load_n, f.plumb_hook - 3.0 * f.Outward());
  EXPECT_NEAR(outward, load_n * (radius_m * std::cos(phi) + height_m * std::sin(phi)), 1e-5);
  EXPECT_NEAR(inward, std::abs(load_n * (radius_m * std::cos(phi) - height_m * std::sin(phi))),
              1e-5);
  // Sideways: the two parts are orthogonal.
  const double side =
      LoadMoment(f.params.geometry, f.joints, load_n, f.plumb_hook + 3.0 * f.SlewPlusMotion());
  EXPECT_NEAR(side, load_n * std::hypot(radius_m * std::cos(phi), height_m * std::sin(phi)), 1e-5);
}

TEST(LoadMomentTest, HookAtTipTakenAsPlumb) {
  const Fixture f;
  EXPECT_NEAR(LoadMoment(f.params.geometry, f.joints, 1000.0, f.pose.tip_world_m),
              1000.0 * f.pose.working_radius_m, 1e-9);
}

}  // namespace
}  // namespace rig::crane
