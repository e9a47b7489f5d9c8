#include "render/interpolation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

namespace rig::render {
namespace {

crane_msgs::lcmt_world_state State(int64_t utime, double hook_x, float body_x, const Eigen::Quaterniond& q) {
  crane_msgs::lcmt_world_state w{};
  w.utime = utime;
  crane_msgs::lcmt_crane_state c{};
  c.utime = utime;
  c.name = "main";
  c.crane_index = 0;
  c.hook_world_m[0] = hook_x;
  c.boom_tip_world_m[2] = 60.0;
  c.slew_rad = 3.0;
  w.cranes.push_back(c);
  w.num_cranes = 1;
  crane_msgs::lcmt_body_pose b{};
  b.id = 7;
  b.kind = 3;
  b.crane_index = -1;
  b.position_m[0] = body_x;
  b.quaternion_wxyz[0] = static_cast<float>(q.w());
  b.quaternion_wxyz[1] = static_cast<float>(q.x());
  b.quaternion_wxyz[2] = static_cast<float>(q.y());
  b.quaternion_wxyz[3] = static_cast<float>(q.z());
  w.bodies.push_back(b);
  w.num_bodies = 1;
  return w;
}

TEST(LerpTest, MidpointIsExact) {
  const Eigen::Vector3d a(0.0, 1.0, -2.0), b(2.0, 5.0, -6.0);
  EXPECT_EQ(Lerp(a, b, 0.5), Eigen::Vector3d(1.0, 3.0, -4.0));
  EXPECT_EQ(Lerp(a, b, 0.0), a);
  EXPECT_EQ(Lerp(a, b, 1.0), b);
}

TEST(SlerpTest, MidpointIsHalfTheRotation) {
  // Tolerance 1e-12: double arithmetic on unit quaternions, a few ulps of sin/acos.
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, -2.0, 0.5).normalized();
  const Eigen::Quaterniond a(Eigen::AngleAxisd(0.3, axis));
  const Eigen::Quaterniond b(Eigen::AngleAxisd(2.3, axis));
  const Eigen::Quaterniond mid = Slerp(a, b, 0.5);
  const Eigen::Quaterniond expected(Eigen::AngleAxisd(1.3, axis));
  EXPECT_NEAR(std::abs(mid.dot(expected)), 1.0, 1e-12);
  EXPECT_NEAR(mid.angularDistance(expected), 0.0, 1e-7);
  EXPECT_NEAR(Slerp(a, b, 0.0).angularDistance(a), 0.0, 1e-7);
  EXPECT_NEAR(Slerp(a, b, 1.0).angularDistance(b), 0.0, 1e-7);
}

TEST(SlerpTest, QuarterTurnAboutZ) {
  const Eigen::Quaterniond a = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond b(Eigen::AngleAxisd(M_PI_2, Eigen::Vector3d::UnitZ()));
  const Eigen::Quaterniond mid = Slerp(a, b, 0.5);
  EXPECT_NEAR(mid.w(), std::cos(M_PI / 8), 1e-14);
  EXPECT_NEAR(mid.z(), std::sin(M_PI / 8), 1e-14);
  EXPECT_NEAR(mid.x(), 0.0, 1e-14);
  EXPECT_NEAR(mid.y(), 0.0, 1e-14);
}

TEST(SlerpTest, TakesTheShortWayForNegatedQuaternions) {
  const Eigen::Quaterniond a = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond b(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond b_negated(-b.coeffs());
  const Eigen::Quaterniond expected(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(Slerp(a, b_negated, 0.5).angularDistance(expected), 0.0, 1e-7);
}

TEST(SlerpTest, NearlyEqualQuaternionsStayUnitAndFinite) {
  const Eigen::Quaterniond a(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitY()));
  const Eigen::Quaterniond b(Eigen::AngleAxisd(1.0 + 1e-9, Eigen::Vector3d::UnitY()));
  const Eigen::Quaterniond mid = Slerp(a, b, 0.5);
  EXPECT_NEAR(mid.norm(), 1.0, 1e-14);
  EXPECT_NEAR(mid.angularDistance(a), 0.5e-9, 1e-12);
}

TEST(LerpAngleTest, GoesTheShortWayAcrossPi) {
  EXPECT_NEAR(std::abs(std::remainder(LerpAngle(3.0, -3.0, 0.5), 2 * M_PI)), M_PI, 1e-12);
  EXPECT_DOUBLE_EQ(LerpAngle(0.2, 0.6, 0.5), 0.4);
}

TEST(StateInterpolatorTest, SamplesTheMidpointBetweenTheLastTwoStates) {
  StateInterpolator interpolator;
  const Eigen::Quaterniond q0 = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond q1(Eigen::AngleAxisd(M_PI_2, Eigen::Vector3d::UnitY()));
  ASSERT_TRUE(interpolator.Push(State(1000000, 10.0, 4.0f, q0)));
  ASSERT_TRUE(interpolator.Push(State(1016000, 12.0, 6.0f, q1)));
  EXPECT_EQ(interpolator.state_interval_us(), 16000);
  RenderState out;
  ASSERT_TRUE(interpolator.Sample(1008000, &out));
  EXPECT_EQ(out.utime, 1008000);
  ASSERT_EQ(out.cranes.size(), 1u);
  EXPECT_EQ(out.cranes[0].hook_world_m.x(), 11.0);
  ASSERT_EQ(out.bodies.size(), 1u);
  EXPECT_NEAR(out.bodies[0].position_m.x(), 5.0, 1e-6);
  const Eigen::Quaterniond expected(Eigen::AngleAxisd(M_PI_4, Eigen::Vector3d::UnitY()));
  EXPECT_NEAR(out.bodies[0].orientation.angularDistance(expected), 0.0, 1e-6);
  // Past the newest state: the newest state, not an extrapolation.
  ASSERT_TRUE(interpolator.Sample(2000000, &out));
  EXPECT_EQ(out.cranes[0].hook_world_m.x(), 12.0);
  // Before the older state: clamped to it.
  ASSERT_TRUE(interpolator.Sample(0, &out));
  EXPECT_EQ(out.cranes[0].hook_world_m.x(), 10.0);
}

TEST(StateInterpolatorTest, RefusesOlderOrRepeatedStates) {
  StateInterpolator interpolator;
  ASSERT_TRUE(interpolator.Push(State(2000, 1.0, 0.0f, Eigen::Quaterniond::Identity())));
  EXPECT_FALSE(interpolator.Push(State(2000, 9.0, 0.0f, Eigen::Quaterniond::Identity())));
  EXPECT_FALSE(interpolator.Push(State(1000, 9.0, 0.0f, Eigen::Quaterniond::Identity())));
  EXPECT_EQ(interpolator.latest_utime(), 2000);
  interpolator.Reset();
  EXPECT_FALSE(interpolator.has_state());
  EXPECT_TRUE(interpolator.Push(State(1000, 9.0, 0.0f, Eigen::Quaterniond::Identity())));
}

TEST(StateInterpolatorTest, DropsNonFinitePosesAndZeroQuaternions) {
  StateInterpolator interpolator;
  auto bad = State(1000, 1.0, std::nanf(""), Eigen::Quaterniond::Identity());
  crane_msgs::lcmt_body_pose zero_q = bad.bodies[0];
  zero_q.id = 8;
  zero_q.position_m[0] = 1.0f;
  zero_q.quaternion_wxyz[0] = 0.0f;
  bad.bodies.push_back(zero_q);
  bad.num_bodies = 2;
  bad.cranes[0].boom_tip_world_m[1] = INFINITY;
  ASSERT_TRUE(interpolator.Push(bad));
  RenderState out;
  ASSERT_TRUE(interpolator.Sample(1000, &out));
  EXPECT_TRUE(out.bodies.empty());
  EXPECT_TRUE(out.cranes.empty());
  EXPECT_EQ(interpolator.stats().dropped_bodies, 2);
  EXPECT_EQ(interpolator.stats().dropped_cranes, 1);
}

TEST(InterpolateStatesTest, MatchesBodiesByIdWhateverTheirOrder) {
  RenderState a, b, out;
  a.utime = 0;
  b.utime = 100;
  BodyView one{1, BodyKind::kRopePiece, 0, Eigen::Vector3d(0, 0, 0), Eigen::Quaterniond::Identity()};
  BodyView two{2, BodyKind::kHookBlock, 0, Eigen::Vector3d(10, 0, 0), Eigen::Quaterniond::Identity()};
  a.bodies = {one, two};
  one.position_m = Eigen::Vector3d(0, 0, 2);
  two.position_m = Eigen::Vector3d(10, 0, 4);
  b.bodies = {two, one};
  InterpolateStates(a, b, 0.5, &out);
  ASSERT_EQ(out.bodies.size(), 2u);
  EXPECT_EQ(out.bodies[0].id, 2);
  EXPECT_EQ(out.bodies[0].position_m, Eigen::Vector3d(10, 0, 2));
  EXPECT_EQ(out.bodies[1].position_m, Eigen::Vector3d(0, 0, 1));
}

// The frame cap's pacing over 60 Hz states (16667 us apart), without the clock: which states a
// renderer at `fps` draws when every frame that should draw state k draws state k + 1 instead
// when `late(k)` (its process did not get a core in time). Returns the frames drawn.
int FramesOverStates(double fps, int states, bool (*late)(int)) {
  constexpr int64_t kInterval_us = 16667;
  const int64_t period_us = static_cast<int64_t>(std::llround(1e6 / fps));
  std::optional<int64_t> due;
  int frames = 1;
  int drawn = 0;  // index of the state drawn last; the first frame draws state 0
  for (int k = 1; k < states; ++k) {
    if (k <= drawn) continue;
    due = NextFrameDueUtime(due, drawn * kInterval_us, period_us);
    int next = k;
    while (next < states && !StateStartsFrame(true, drawn * kInterval_us, next * kInterval_us, *due, kInterval_us)) {
      ++next;
    }
    if (next >= states) break;
    if (late(next) && next + 1 < states) ++next;
    drawn = next;
    k = next;
    ++frames;
  }
  return frames;
}

TEST(FramePacingTest, A30FpsCapOver60HzStatesAveragesThirtyAndMakesUpLateFramesWithin1Frame) {
  auto never = [](int) { return false; };
  auto every_seventh = [](int k) { return k % 7 == 0; };
  // 600 states = 10 s: 300 frames at 30 fps, every other state.
  EXPECT_NEAR(FramesOverStates(30.0, 601, never), 301, 1);
  // Late frames are made up: still 300 in 10 s (the pacing counts from the due time, not from
  // the state a late frame drew); counting from the state drawn would give about 260.
  EXPECT_NEAR(FramesOverStates(30.0, 601, every_seventh), 301, 1);
  // The 60 fps default draws every state, late or not.
  EXPECT_EQ(FramesOverStates(60.0, 601, never), 601);
  EXPECT_NEAR(FramesOverStates(60.0, 601, every_seventh), 601 - 600 / 7, 2);  // a late frame skips one
  // 20 fps: every third state.
  EXPECT_NEAR(FramesOverStates(20.0, 601, never), 201, 1);
}

TEST(FramePacingTest, FirstStateAJumpBackAndAPauseStartFramesWithoutWaitingForTheDueTime) {
  EXPECT_TRUE(StateStartsFrame(false, 0, 0, 999999, 16667));             // nothing drawn yet
  EXPECT_TRUE(StateStartsFrame(true, 5000000, 2000000, 5033333, 16667));  // a backtrack
  EXPECT_FALSE(StateStartsFrame(true, 5000000, 5000000, 4000000, 16667)); // the same state again
  EXPECT_FALSE(StateStartsFrame(true, 5000000, 5016667, 5033333, 16667)); // not due: skipped at 30 fps
  EXPECT_TRUE(StateStartsFrame(true, 5000000, 5033333, 5033333, 16667));
  // Anchoring: at the start, after a pause (the due time ran ahead of a sim time that stood
  // still) and after a seek, the next frame is due one period after the state drawn.
  EXPECT_EQ(NextFrameDueUtime(std::nullopt, 7000000, 33333), 7033333);
  EXPECT_EQ(NextFrameDueUtime(7033333, 7033333, 33333), 7066666);  // in step
  EXPECT_EQ(NextFrameDueUtime(7033333, 7050000, 33333), 7066666);  // a late frame: kept
  EXPECT_EQ(NextFrameDueUtime(9000000, 7050000, 33333), 7083333);  // ran ahead: anchored
  EXPECT_EQ(NextFrameDueUtime(1000000, 7050000, 33333), 7083333);  // a seek forward
}

TEST(LiveRenderTimeTest, OneIntervalBehindAndNeverPastTheNewestState) {
  EXPECT_EQ(LiveRenderTime(1000000, 16667, 0.0, 1.0), 1000000 - 16667);
  EXPECT_EQ(LiveRenderTime(1000000, 16667, 0.008, 1.0), 1000000 - 16667 + 8000);
  EXPECT_EQ(LiveRenderTime(1000000, 16667, 5.0, 1.0), 1000000);
  EXPECT_EQ(LiveRenderTime(1000000, 16667, 0.004, 2.0), 1000000 - 16667 + 8000);
  EXPECT_EQ(LiveRenderTime(1000000, 16667, 0.004, NAN), 1000000 - 16667 + 4000);
}

}  // namespace
}  // namespace rig::render
