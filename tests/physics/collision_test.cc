// Collisions of the suspension model with the steel structure, and the numerical guard.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/distance.h"
#include "physics/simulation.h"
#include "test_scenarios.h"

namespace rig::physics {
namespace {

using testing::EmptySite;
using testing::LuffForRadius;
using testing::TestCrane;

// The crane travels along world +y (heading 90 deg) with its boom slewed to world -x; its hook
// hangs 5 m above the ground at (-10.5, 0). A column (0.4 m along y, 2 m across, `height_m`
// tall, `depth_m` across) stands in its path at y = +3 m. Dragged past it, the line from the hook
// to the tip crosses the column's line at 7 to 9 m up: a 6.5 m column lets the rope over it, a
// 12 m one catches the rope on its top.
Scenario HookBesideColumn(double height_m = 6.5, double depth_m = 2.0) {
  Scenario s = EmptySite();
  CraneSetup c = TestCrane("main", 0.0, 0.0, 30.0);
  c.crane.geometry.theta1_rad = M_PI / 2;
  const double luff = LuffForRadius(c.crane.geometry, 10.5);
  const double tip_z = std::cos(luff) * 30.0 + 3.0;
  c.initial_joints = {0.0, -M_PI / 2, luff, tip_z - 5.0 - 0.6};
  s.cranes.push_back(c);
  SteelElement column;
  column.id = 0;
  column.kind = SteelKind::kColumn;
  column.start_m = Eigen::Vector3d(-10.5, 3.0, 0.0);
  column.end_m = Eigen::Vector3d(-10.5, 3.0, height_m);
  column.depth_m = depth_m;  // across the hook's path: a narrow one lets the hook slide off its edge
  column.width_m = 0.4;
  s.steel.push_back(column);
  // A second member far away, so the broad phase has something to reject.
  SteelElement far = column;
  far.id = 1;
  far.start_m = Eigen::Vector3d(40.0, 40.0, 0.0);
  far.end_m = Eigen::Vector3d(40.0, 40.0, 12.0);
  s.steel.push_back(far);
  return s;
}

class HookIntoColumnTest : public ::testing::TestWithParam<BroadPhase> {};

TEST_P(HookIntoColumnTest, RaisesAnEventAndDoesNotPassThrough) {
  const Scenario s = HookBesideColumn();
  Simulation sim(s, GetParam());
  // Travel drives the boom tip along +y, past the column; the hook is dragged into it.
  crane::OperatorCommand cmd;
  cmd.travel_forward = 1.0;
  double max_hook_y = -1e9;
  for (int i = 0; i < 40000; ++i) {  // 40 s at 0.2 m/s: the tip travels about 8 m
    sim.SetCommand(0, cmd);
    ASSERT_TRUE(sim.Step()) << sim.stop_reason();
    max_hook_y = std::max(max_hook_y, sim.readings(0).hook_world_m.y());
  }
  // The tip went well past the column; the hook stayed on this side of its face.
  EXPECT_GT(sim.readings(0).boom.tip_world_m.y(), 6.0);
  const double face_y = 3.0 - 0.2, hook_half_width = 0.5 * s.cranes[0].rigging.hook_block_size_m.y();
  EXPECT_LT(max_hook_y, face_y - hook_half_width + 0.02) << "hook passed into the column";
  ASSERT_GE(sim.clash_count(), 1);
  EXPECT_LE(sim.clash_count(), 4) << "one sustained contact must not be reported as many events";
  bool hook_event = false;
  for (const CollisionEvent& e : sim.events()) {
    const bool steel_a = e.a.kind == GeomKind::kSteel, steel_b = e.b.kind == GeomKind::kSteel;
    const GeomTag other = steel_a ? e.b : e.a;
    if ((steel_a || steel_b) && (steel_a ? e.a.index : e.b.index) == 0 &&
        (other.kind == GeomKind::kHookBlock || other.kind == GeomKind::kRopePiece)) {
      hook_event = hook_event || other.kind == GeomKind::kHookBlock;
      EXPECT_TRUE(e.clash);
      EXPECT_NEAR(e.position_m.y(), face_y, 0.1);
      EXPECT_GT(e.time_s, 0.5);
    }
    EXPECT_NE(steel_a ? e.a.index : (steel_b ? e.b.index : -1), 1) << "the far member was touched";
  }
  EXPECT_TRUE(hook_event);
  EXPECT_EQ(DescribeGeom(GeomTag{GeomKind::kHookBlock, 0, 0}, sim.crane_names()), "main/hook_block");
  EXPECT_EQ(DescribeGeom(GeomTag{GeomKind::kSteel, -1, 7}, sim.crane_names()), "steel/7");
}

// Rope on steel: the same drag past a 12 m column, 6 m across. The rope (not only the hook) must
// meet it: a clash of the rope with the column's top, the rope draped over the top (the hook,
// below the top, stays on its side), not passing through the member between its pieces. (On a
// 2 m column the line over the top lifts the hook against the face until, after 30 s, it slips
// off the edge and swings past: what a hook jammed on a column does.)
TEST(RopeOnSteelTest, RopeDraggedOverAColumnTopRaisesARopeClashWithin0p5m) {
  const Scenario s = HookBesideColumn(12.0, 6.0);
  Simulation sim(s);
  crane::OperatorCommand cmd;
  cmd.travel_forward = 1.0;
  double max_hook_y = -1e9;
  for (int i = 0; i < 40000; ++i) {
    sim.SetCommand(0, cmd);
    ASSERT_TRUE(sim.Step()) << sim.stop_reason();
    max_hook_y = std::max(max_hook_y, sim.readings(0).hook_world_m.y());
  }
  const double face_y = 3.0 - 0.2, hook_half_width = 0.5 * s.cranes[0].rigging.hook_block_size_m.y();
  EXPECT_LT(max_hook_y, face_y - hook_half_width + 0.02);
  bool rope_on_top = false;
  for (const CollisionEvent& e : sim.events()) {
    const bool rope = e.a.kind == GeomKind::kRopePiece || e.b.kind == GeomKind::kRopePiece;
    const bool steel = e.a.kind == GeomKind::kSteel || e.b.kind == GeomKind::kSteel;
    if (rope && steel) {
      EXPECT_TRUE(e.clash);
      rope_on_top = rope_on_top || std::abs(e.position_m.z() - 12.0) < 0.5;
    }
  }
  EXPECT_TRUE(rope_on_top) << "no clash of the rope with the column's top (12 m)";
  // Draped over the top: every rope piece's centre is on the crane's side of the column or above it.
  const CraneRig& rig = sim.suspension().rig(0);
  for (size_t k = 0; k < rig.beads.size(); ++k) {
    const Eigen::Vector3d p = sim.suspension().Position_m(rig.beads[k]);
    const bool inside = p.y() > face_y && p.y() < 3.2 && p.z() < 12.0 && std::abs(p.x() + 10.5) < 3.0;
    EXPECT_FALSE(inside) << "rope piece " << k << " inside the column at " << p.transpose();
  }
}

// Rope against the other crane's boom: the main hook hangs at (-10.5, 0) on a 26 m line; the tail
// crane (boom toward +x, tip at radius 14 m) travels along -y, its boom crossing the main line
// 22.6 m up. The line must be caught (a clash of the main rope with the tail boom) and pushed
// along, not passed through.
TEST(RopeOnSteelTest, OtherCranesBoomCatchesTheRopeAndDoesNotPassIt) {
  Scenario s = EmptySite();
  CraneSetup main = TestCrane("main", 0.0, 0.0, 30.0);
  main.crane.geometry.theta1_rad = M_PI / 2;
  const double luff = LuffForRadius(main.crane.geometry, 10.5);
  main.initial_joints = {0.0, -M_PI / 2, luff, std::cos(luff) * 30.0 + 3.0 - 5.0 - 0.6};
  CraneSetup tail = TestCrane("tail", -21.0, 3.0, 30.0);
  tail.crane.geometry.theta1_rad = M_PI / 2;
  tail.initial_joints = {0.0, M_PI / 2, LuffForRadius(tail.crane.geometry, 14.0), 20.0};
  s.cranes = {main, tail};
  Simulation sim(s);
  crane::OperatorCommand back;
  back.travel_forward = -1.0;
  double worst_penetration_m = 0.0;
  for (int i = 0; i < 30000; ++i) {  // 30 s at up to 0.2 m/s: the tail boom moves about 5 m
    sim.SetCommand(1, back);
    ASSERT_TRUE(sim.Step()) << sim.stop_reason();
    // How deep the main line's axis is inside the tail boom's surface (both as capsules).
    const Segment boom{sim.readings(1).boom.foot_world_m, sim.readings(1).boom.tip_world_m};
    const CraneRig& rig = sim.suspension().rig(0);
    Eigen::Vector3d upper = sim.suspension().Position_m(rig.tip);
    for (dBodyID bead : rig.beads) {
      const Eigen::Vector3d lower = sim.suspension().Position_m(bead);
      const double gap = SegmentSegment({upper, lower}, boom).distance_m - kBoomRadius_m - s.cranes[0].rope.radius_m;
      worst_penetration_m = std::max(worst_penetration_m, -gap);
      upper = lower;
    }
  }
  EXPECT_LT(sim.readings(1).boom.tip_world_m.y(), -1.0) << "the tail boom must have passed the line's start";
  bool clash = false;
  for (const CollisionEvent& e : sim.events()) {
    const bool rope_boom = (e.a.kind == GeomKind::kRopePiece && e.b.kind == GeomKind::kBoom) ||
                           (e.b.kind == GeomKind::kRopePiece && e.a.kind == GeomKind::kBoom);
    clash = clash || (rope_boom && e.a.crane_index != e.b.crane_index && e.clash);
  }
  EXPECT_TRUE(clash) << "no clash of the main rope with the tail boom";
  // Caught and pushed along, not passed through. The contact acts on the lower bead of the link
  // it touches; touched near its upper bead, the link pivots and sinks in until the lower bead
  // has moved it clear: 8 cm measured on these 2.4 m links. A line passing through would reach
  // the boom's axis, 0.7 m in.
  EXPECT_LT(worst_penetration_m, 0.15);
}

INSTANTIATE_TEST_SUITE_P(BroadPhases, HookIntoColumnTest,
                         ::testing::Values(BroadPhase::kOwnQuadTree, BroadPhase::kOdeQuadTree, BroadPhase::kOdeHash,
                                           BroadPhase::kOdeSimple),
                         [](const auto& info) { return std::string(BroadPhaseName(info.param)) == "ode-quadtree"
                                                           ? std::string("ode_quadtree")
                                                           : std::string(BroadPhaseName(info.param)); });

TEST(GuardTest, StopsWithAReportWhenAJointSeparates) {
  Scenario s = HookBesideColumn();
  s.steel.clear();
  s.sim.guard_joint_error_m = 0.01;
  Simulation sim(s);
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(sim.Step());
  // Tear the hook away from its rope: the constraint cannot be met within one step.
  const CraneRig& rig = sim.suspension().rig(0);
  const Eigen::Vector3d p = sim.suspension().Position_m(rig.hook);
  dBodySetPosition(rig.hook, p.x() + 3.0, p.y(), p.z());
  EXPECT_FALSE(sim.Step());
  EXPECT_TRUE(sim.stopped());
  EXPECT_NE(sim.stop_reason().find("joint separated"), std::string::npos) << sim.stop_reason();
  EXPECT_FALSE(sim.Step()) << "a stopped simulation must stay stopped";
}

TEST(GuardTest, StopsOnNonFiniteState) {
  Scenario s = HookBesideColumn();
  Simulation sim(s);
  const CraneRig& rig = sim.suspension().rig(0);
  dBodySetLinearVel(rig.hook, NAN, 0.0, 0.0);
  EXPECT_FALSE(sim.Step());
  EXPECT_NE(sim.stop_reason().find("non-finite"), std::string::npos) << sim.stop_reason();
}

TEST(CommandTest, NonFiniteAndOutOfRangeCommandsAreCleanedAndCounted) {
  Scenario s = HookBesideColumn();
  Simulation sim(s);
  crane::OperatorCommand cmd;
  cmd.hoist_up = NAN;
  cmd.slew_left = 7.0;
  cmd.boom_up = -INFINITY;
  sim.SetCommand(0, cmd);
  EXPECT_EQ(sim.control(0).command.hoist_up, 0.0);
  EXPECT_EQ(sim.control(0).command.slew_left, 1.0);
  EXPECT_EQ(sim.control(0).command.boom_up, 0.0);
  EXPECT_EQ(sim.control(0).command_stats.non_finite, 2);
  EXPECT_EQ(sim.control(0).command_stats.clamped, 1);
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(sim.Step());
  for (double q : sim.control(0).joints.position) EXPECT_TRUE(std::isfinite(q));
}

}  // namespace
}  // namespace rig::physics
