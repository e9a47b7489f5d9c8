// DH chain vs the paper's Eq. 2, and the boom pose figures for known configurations.
#include "crane/dh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "crane/kinematics.h"

namespace rig::crane {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTolerance_m = 1e-9;  // lengths up to ~1000 m, so ~1e-12 relative

CraneGeometry TestGeometry() {
  CraneGeometry g;
  g.x0_m = 12.0;
  g.y0_m = -7.0;
  g.z0_m = 0.5;
  g.theta1_rad = 0.3;
  g.d1_m = 3.0;
  g.a2_m = 1.5;
  g.d3_m = 0.4;
  g.d4_m = 60.0;
  return g;
}

void ExpectMatrixNear(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b, double tolerance) {
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      EXPECT_NEAR(a(r, c), b(r, c), tolerance) << "entry (" << r << ", " << c << ")";
    }
  }
}

TEST(ModifiedDhTransformTest, EqualsProductOfElementaryMotions) {
  const double alpha = 0.7, a = 2.5, theta = -1.1, d = 4.0;
  Eigen::Affine3d expected = Eigen::Affine3d::Identity();
  expected.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  expected.translate(Eigen::Vector3d(a, 0, 0));
  expected.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  expected.translate(Eigen::Vector3d(0, 0, d));
  ExpectMatrixNear(ModifiedDhTransform(alpha, a, theta, d), expected.matrix(), 1e-14);
}

TEST(ModifiedDhTransformTest, IsRigid) {
  const Eigen::Matrix4d t = ModifiedDhTransform(kPi / 2, 1.5, 0.4, -0.3);
  const Eigen::Matrix3d r = t.block<3, 3>(0, 0);
  EXPECT_NEAR((r * r.transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-14);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
  EXPECT_EQ(t.row(3), Eigen::RowVector4d(0, 0, 0, 1));
}

TEST(ChainTransformTest, EmptyChainIsBase) {
  const Eigen::Matrix4d base = CraneBaseTransform(TestGeometry(), 3.0);
  EXPECT_EQ(ChainTransform(base, {}), base);
}

TEST(CraneDhLinksTest, MatchesNotesTable) {
  const CraneGeometry g = TestGeometry();
  const std::vector<DhLink> links = CraneDhLinks(g, 0.25, 0.6);
  ASSERT_EQ(links.size(), 3u);
  EXPECT_EQ(links[0].alpha_prev_rad, 0.0);
  EXPECT_EQ(links[0].a_prev_m, 0.0);
  EXPECT_EQ(links[0].d_m, g.d1_m);
  EXPECT_EQ(links[0].theta_rad, 0.25);
  EXPECT_DOUBLE_EQ(links[1].alpha_prev_rad, kPi / 2);
  EXPECT_EQ(links[1].a_prev_m, g.a2_m);
  EXPECT_EQ(links[1].d_m, g.d3_m);
  EXPECT_EQ(links[1].theta_rad, 0.6);
  EXPECT_DOUBLE_EQ(links[2].alpha_prev_rad, -kPi / 2);
  EXPECT_EQ(links[2].a_prev_m, 0.0);
  EXPECT_EQ(links[2].d_m, g.d4_m);
  EXPECT_EQ(links[2].theta_rad, 0.0);
}

// 1000 random parameter sets, all 16 entries of chain vs Eq. 2 within 1e-9.
TEST(BoomTipTransformTest, ChainEqualsEq2ForRandomParameters) {
  std::mt19937_64 rng(20100501);
  std::uniform_real_distribution<double> position(-500.0, 500.0);
  std::uniform_real_distribution<double> angle(-2 * kPi, 2 * kPi);
  std::uniform_real_distribution<double> length(0.0, 120.0);
  std::uniform_real_distribution<double> offset(-5.0, 5.0);
  for (int i = 0; i < 1000; ++i) {
    CraneGeometry g;
    g.x0_m = position(rng);
    g.y0_m = position(rng);
    g.z0_m = offset(rng) * 10.0;
    g.theta1_rad = angle(rng);
    g.d1_m = length(rng) / 10.0;
    g.a2_m = offset(rng);
    g.d3_m = offset(rng);
    g.d4_m = length(rng);
    const double travel = position(rng) / 5.0;
    const double slew = angle(rng);
    const double luff = angle(rng) / 4.0;
    SCOPED_TRACE(::testing::Message() << "parameter set " << i);
    ExpectMatrixNear(BoomTipTransform(g, travel, slew, luff),
                     BoomTipTransformEq2(g, travel, slew, luff), kTolerance_m);
  }
}

TEST(CraneBaseTransformTest, TravelMovesAlongHeading) {
  CraneGeometry g = TestGeometry();
  g.theta1_rad = kPi / 2;  // heading +y
  const Eigen::Matrix4d base = CraneBaseTransform(g, 5.0);
  EXPECT_NEAR(base(0, 3), g.x0_m, 1e-12);
  EXPECT_NEAR(base(1, 3), g.y0_m + 5.0, 1e-12);
  EXPECT_NEAR(base(2, 3), g.z0_m, 1e-12);
}

TEST(BoomPoseTest, VerticalBoomTipStraightAboveFoot) {
  const CraneGeometry g = TestGeometry();
  const double slew = 0.8;
  const BoomPose pose = ComputeBoomPose(g, {2.0, slew, 0.0, 10.0});
  EXPECT_NEAR(pose.tip_world_m.z(), g.z0_m + g.d1_m + g.d4_m, kTolerance_m);
  EXPECT_NEAR(pose.tip_world_m.x(), pose.foot_world_m.x(), kTolerance_m);
  EXPECT_NEAR(pose.tip_world_m.y(), pose.foot_world_m.y(), kTolerance_m);
  EXPECT_NEAR(pose.foot_world_m.z(), g.z0_m + g.d1_m, kTolerance_m);
  // The foot is a2 radially and d3 laterally from the slew axis (frame 2: (a2, -d3)).
  const double c12 = std::cos(g.theta1_rad + slew), s12 = std::sin(g.theta1_rad + slew);
  EXPECT_NEAR(pose.tip_world_m.x(), pose.slew_axis_world_m.x() + c12 * g.a2_m + s12 * g.d3_m,
              kTolerance_m);
  EXPECT_NEAR(pose.tip_world_m.y(), pose.slew_axis_world_m.y() + s12 * g.a2_m - c12 * g.d3_m,
              kTolerance_m);
  EXPECT_NEAR(pose.working_radius_m, std::hypot(g.a2_m, g.d3_m), kTolerance_m);
  EXPECT_NEAR(pose.boom_angle_rad, kPi / 2, 1e-15);
}

TEST(BoomPoseTest, RadiusAndBoomAngleAtThirtyDegreesFromVertical) {
  CraneGeometry g = TestGeometry();
  g.d3_m = 0.0;
  const double luff = kPi / 6;
  const BoomPose pose = ComputeBoomPose(g, {0.0, 1.2, luff, 10.0});
  EXPECT_NEAR(pose.working_radius_m, std::abs(g.a2_m - 0.5 * g.d4_m), kTolerance_m);
  EXPECT_NEAR(pose.boom_angle_rad, kPi / 3, 1e-15);
  EXPECT_NEAR(pose.tip_world_m.z(), g.z0_m + g.d1_m + g.d4_m * std::cos(luff), kTolerance_m);
}

TEST(BoomPoseTest, RadiusIncludesLateralOffset) {
  const CraneGeometry g = TestGeometry();
  const double luff = 0.5;
  const BoomPose pose = ComputeBoomPose(g, {-3.0, -0.4, luff, 10.0});
  EXPECT_NEAR(pose.working_radius_m, std::hypot(g.a2_m - std::sin(luff) * g.d4_m, g.d3_m),
              kTolerance_m);
}

TEST(BoomPoseTest, FramesAndSlewAxis) {
  const CraneGeometry g = TestGeometry();
  const std::array<double, kAxisCount> joints{4.0, 0.9, 0.35, 20.0};
  const BoomPose pose = ComputeBoomPose(g, joints);
  const std::vector<DhLink> links = CraneDhLinks(g, joints[kSlew], joints[kLuff]);
  const Eigen::Matrix4d foot =
      ChainTransform(CraneBaseTransform(g, joints[kTravel]), {links[0], links[1]});
  ExpectMatrixNear(pose.world_T_foot, foot, kTolerance_m);
  ExpectMatrixNear(pose.world_T_tip,
                   BoomTipTransformEq2(g, joints[kTravel], joints[kSlew], joints[kLuff]),
                   kTolerance_m);
  EXPECT_TRUE(pose.foot_world_m.isApprox(foot.block<3, 1>(0, 3)));
  EXPECT_NEAR(pose.slew_axis_world_m.x(), g.x0_m + 4.0 * std::cos(g.theta1_rad), 1e-12);
  EXPECT_NEAR(pose.slew_axis_world_m.y(), g.y0_m + 4.0 * std::sin(g.theta1_rad), 1e-12);
  EXPECT_NEAR(pose.slew_axis_world_m.z(), g.z0_m, 1e-12);
  // The boom runs from foot to tip with length d4.
  EXPECT_NEAR((pose.tip_world_m - pose.foot_world_m).norm(), g.d4_m, kTolerance_m);
  // Radius is the horizontal slew axis -> tip distance.
  const Eigen::Vector3d arm = pose.tip_world_m - pose.slew_axis_world_m;
  EXPECT_NEAR(pose.working_radius_m, std::hypot(arm.x(), arm.y()), 1e-12);
}

TEST(AxisNameTest, NamesEveryAxis) {
  EXPECT_STREQ(AxisName(kTravel), "travel");
  EXPECT_STREQ(AxisName(kSlew), "slew");
  EXPECT_STREQ(AxisName(kLuff), "luff");
  EXPECT_STREQ(AxisName(kHoist), "hoist");
  EXPECT_STREQ(AxisName(4), "?");
  EXPECT_STREQ(AxisName(-1), "?");
}

}  // namespace
}  // namespace rig::crane
