// Clearances of the load, hooks, ropes and booms to the steel and to the other crane.
//
// References: the drawing of each scene (where the member's face is, how wide the hook block and
// the rope are), not the monitor's shapes; for the load, the exact distance of its cylinder to a
// beam; and, for the quadtree search, a brute-force pass over every member and part shape.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "config/rig_config.h"
#include "physics/clearance.h"
#include "physics/simulation.h"
#include "physics/steel_scene.h"
#include "test_scenarios.h"

namespace rig::physics {
namespace {

using Eigen::Vector3d;
using testing::CraneWithHookAt;
using testing::EmptySite;

SteelElement Member(int id, SteelKind kind, const Vector3d& start, const Vector3d& end, double depth, double width) {
  SteelElement e;
  e.id = id;
  e.kind = kind;
  e.start_m = start;
  e.end_m = end;
  e.depth_m = depth;
  e.width_m = width;
  return e;
}

int PartIndex(const ClearanceMonitor& m, const std::string& name) {
  for (size_t i = 0; i < m.parts().size(); ++i) {
    if (m.parts()[i].name == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << "no part " << name;
  return 0;
}

const Clearance& Of(const Simulation& sim, const std::string& part) {
  return sim.clearance().clearances()[static_cast<size_t>(PartIndex(sim.clearance(), part))];
}

// Half the hook block's extent along world y, from its drawing and its present attitude.
double HookHalfWidthY_m(const Simulation& sim, int crane) {
  const Eigen::Matrix3d r = sim.suspension().Rotation(sim.suspension().rig(crane).hook);
  return (r.cwiseAbs() * (0.5 * sim.scenario().cranes[crane].rigging.hook_block_size_m)).y();
}

// A 6.5 m column (0.4 m along y, face at y = 2.8 m) beside the hook, and a beam along x at 15 m
// whose near face is 1.075 m from the rope's axis.
TEST(ClearanceTest, HookAndRopeToSteelMatchTheDrawingWithin5mm) {
  Scenario s = EmptySite();
  s.cranes.push_back(CraneWithHookAt("main", 0.0));
  s.steel.push_back(Member(0, SteelKind::kColumn, {-10.5, 3.0, 0.0}, {-10.5, 3.0, 6.5}, 2.0, 0.4));
  s.steel.push_back(Member(1, SteelKind::kBeam, {-14.0, 1.2, 15.0}, {-9.0, 1.2, 15.0}, 0.5, 0.25));
  s.steel.push_back(Member(2, SteelKind::kColumn, {40.0, 40.0, 0.0}, {40.0, 40.0, 12.0}, 0.4, 0.4));
  Simulation sim(s);
  ASSERT_TRUE(testing::StepFor(&sim, 0.5));
  const double hook_y = sim.readings(0).hook_world_m.y(), tip_y = sim.readings(0).boom.tip_world_m.y();

  const Clearance& hook = Of(sim, "main/hook");
  EXPECT_EQ(hook.obstacle, ObstacleKind::kSteel);
  EXPECT_EQ(hook.obstacle_id, 0);
  EXPECT_NEAR(hook.distance_m, 2.8 - hook_y - HookHalfWidthY_m(sim, 0), 0.005);
  EXPECT_EQ(hook.level, 1) << "2.5 m is inside the 3 m warning distance";
  EXPECT_EQ(sim.clearance().ObstacleName(hook), "steel/0 (column)");

  const Clearance& rope = Of(sim, "main/rope");
  EXPECT_EQ(rope.obstacle_id, 1);
  EXPECT_NEAR(rope.distance_m, 1.2 - 0.125 - tip_y - s.cranes[0].rope.radius_m, 0.005);
  EXPECT_EQ(rope.level, 2) << "0.975 m is inside the 1 m alarm distance";
  EXPECT_NEAR(rope.on_obstacle_m.y(), 1.075, 1e-6) << "the closest point lies on the beam's near face";
  EXPECT_NEAR(rope.on_part_m.z(), 15.0, 0.3);

  // The same two members moved 1 m further off: the figures follow (a check that can fail).
  for (SteelElement& e : s.steel) {
    if (e.id < 2) e.start_m.y() += 1.0, e.end_m.y() += 1.0;
  }
  Simulation moved(s);
  ASSERT_TRUE(testing::StepFor(&moved, 0.5));
  EXPECT_NEAR(Of(moved, "main/hook").distance_m, hook.distance_m + 1.0, 0.005);
  EXPECT_NEAR(Of(moved, "main/rope").distance_m, rope.distance_m + 1.0, 0.005);
}

// The load lying on the ground, axis along x, radius 2.25 m: a column 1.5 m beside its shell, one
// 3 m beyond its flat end, a light beam along the shell at 45 degrees 1 m from it (all exact),
// and a small cube off the rim, where the figure is a lower bound within 0.86 % of (radius +
// distance).
TEST(ClearanceTest, LoadToSteelIsExactBesideTheShellAndWithin0p86PercentOffTheRim) {
  Scenario s = EmptySite();
  s.load.mass_kg = 50000.0;
  s.load.length_m = 20.0;
  s.load.diameter_m = 4.5;
  s.load.initial_position_m = {0.0, 0.0, 2.25};
  s.load.lugs = {{"top", {2.25, 0.0, 8.0}}};
  s.cranes.push_back(CraneWithHookAt("main", 40.0));
  s.cranes.back().rigging.lugs.clear();
  const double r = 2.25;
  s.steel.push_back(Member(0, SteelKind::kColumn, {4.0, r + 1.5 + 0.2, 0.0}, {4.0, r + 1.5 + 0.2, 8.0}, 2.0, 0.4));
  s.steel.push_back(Member(1, SteelKind::kColumn, {10.0 + 3.0 + 1.0, 0.0, 0.0}, {14.0, 0.0, 8.0}, 2.0, 0.4));
  {
    Simulation sim(s);
    const Clearance& c = Of(sim, "load");
    EXPECT_EQ(c.obstacle_id, 0);
    EXPECT_NEAR(c.distance_m, 1.5, 1e-6);
  }
  // Move the side column away: the end column, 3 m beyond the flat end, is nearest.
  s.steel[0].start_m.y() += 5.0, s.steel[0].end_m.y() += 5.0;
  {
    Simulation sim(s);
    const Clearance& c = Of(sim, "load");
    EXPECT_EQ(c.obstacle_id, 1);
    EXPECT_NEAR(c.distance_m, 3.0, 1e-6);
  }
  // A 0.2 m square beam along the shell at 45 degrees: its corner is 1 m from the shell.
  s.steel.resize(1);
  s.steel[0].start_m.y() += 30.0, s.steel[0].end_m.y() += 30.0;
  const double rho = r + 1.0 + 0.1 * std::sqrt(2.0);
  const Vector3d c45(0.0, rho * std::cos(M_PI / 4), 2.25 + rho * std::sin(M_PI / 4));
  s.steel.push_back(Member(1, SteelKind::kBeam, c45 - Vector3d(6, 0, 0), c45 + Vector3d(6, 0, 0), 0.2, 0.2));
  {
    Simulation sim(s);
    const Clearance& c = Of(sim, "load");
    EXPECT_EQ(c.obstacle_id, 1);
    EXPECT_NEAR(c.distance_m, 1.0, 1e-6);
  }
  // A 0.2 m cube beyond the flat end (x = 10 m) and above the shell (z = 4.5 m), 0.8 m past each:
  // its lower edge along y is sqrt(0.7^2 + 0.7^2) = 0.990 m from the rim.
  s.steel.resize(1);
  const Vector3d cube(10.0 + 0.8, 0.0, 4.5 + 0.8);
  s.steel.push_back(Member(1, SteelKind::kBrace, cube - Vector3d(0, 0.1, 0), cube + Vector3d(0, 0.1, 0), 0.2, 0.2));
  Simulation sim(s);
  const Clearance& c = Of(sim, "load");
  const double truth = std::hypot(0.7, 0.7);
  EXPECT_EQ(c.obstacle_id, 1);
  EXPECT_LE(c.distance_m, truth + 1e-9) << "never more than the true clearance";
  EXPECT_GE(c.distance_m, truth - 0.0086 * (r + truth));
  std::printf("load off the rim: %.4f m reported, %.4f m true\n", c.distance_m, truth);
}

// Two cranes side by side, 3 m apart along y, hooks at the same height: each part's nearest is
// a part of the other crane, at the gap between their drawings.
TEST(ClearanceTest, CraneToCraneMatchesTheDrawingWithin5mm) {
  Scenario s = EmptySite();
  s.cranes.push_back(CraneWithHookAt("main", 0.0));
  s.cranes.push_back(CraneWithHookAt("tail", 3.0));
  Simulation sim(s);
  ASSERT_TRUE(testing::StepFor(&sim, 0.5));
  const double gap_y = sim.readings(1).hook_world_m.y() - sim.readings(0).hook_world_m.y();
  ASSERT_NEAR(gap_y, 3.0, 0.01);
  const Clearance& boom = Of(sim, "main/boom");
  EXPECT_EQ(sim.clearance().ObstacleName(boom), "tail/boom");
  EXPECT_NEAR(boom.distance_m, 3.0 - 2 * kBoomRadius_m, 0.005);
  const Clearance& hook = Of(sim, "main/hook");
  EXPECT_EQ(sim.clearance().ObstacleName(hook), "tail/hook");
  EXPECT_NEAR(hook.distance_m, gap_y - HookHalfWidthY_m(sim, 0) - HookHalfWidthY_m(sim, 1), 0.005);
  // The rope's nearest is the other boom, whose tip it hangs beside.
  const Clearance& rope = Of(sim, "main/rope");
  EXPECT_EQ(sim.clearance().ObstacleName(rope), "tail/boom");
  EXPECT_NEAR(rope.distance_m, 3.0 - kBoomRadius_m - s.cranes[0].rope.radius_m, 0.005);
  // Symmetric, and the load (far away) has nothing within the watch distance.
  EXPECT_NEAR(Of(sim, "tail/boom").distance_m, boom.distance_m, 1e-9);
  const Clearance& load = Of(sim, "load");
  EXPECT_EQ(load.obstacle, ObstacleKind::kNone);
  EXPECT_EQ(load.distance_m, s.clearance.watch_m);
  EXPECT_EQ(load.level, 0);
  // Thresholds equal to the watch distance: "nothing within" is still no warning.
  s.clearance.warning_m = s.clearance.alarm_m = s.clearance.watch_m;
  Simulation equal(s);
  EXPECT_EQ(Of(equal, "load").level, 0);
}

// Measured every clearance.period_s (10 ms at dt = 1 ms by default), or every step with 0.
TEST(ClearanceTest, MeasuredEveryPeriodOrEveryStep) {
  for (double period : {0.01, 0.0}) {
    Scenario s = EmptySite();
    s.cranes.push_back(CraneWithHookAt("main", 0.0));
    s.cranes.push_back(CraneWithHookAt("tail", 3.0));
    s.clearance.period_s = period;
    Simulation sim(s);
    crane::OperatorCommand closer;
    closer.travel_forward = -1.0;  // the tail toward the main crane
    ASSERT_TRUE(testing::StepFor(&sim, 1.0));
    for (int i = 0; i < 20; ++i) {
      const double before = Of(sim, "main/boom").distance_m;
      sim.SetCommand(1, closer);
      ASSERT_TRUE(sim.Step());
      const bool due = period == 0.0 || sim.step_count() % 10 == 0;
      if (due) {
        EXPECT_LT(Of(sim, "main/boom").distance_m, before) << "step " << sim.step_count();
      } else {
        EXPECT_EQ(Of(sim, "main/boom").distance_m, before) << "step " << sim.step_count();
      }
    }
  }
}

// Brute force: every part's shapes against every member and the other crane's parts, with no
// broad phase and no search margin.
double BruteForce(const ClearanceMonitor& m, const Scenario& s, int part) {
  const ClearancePart& p = m.parts()[static_cast<size_t>(part)];
  auto to_shape = [&](const ConvexShape& other) {
    double d = INFINITY;
    for (int k = 0; k < p.shape_count; ++k) {
      d = std::min(d, ShapeDistance(p.shapes[static_cast<size_t>(k)], other).distance_m);
    }
    return d;
  };
  double best = m.params().watch_m;
  for (const SteelElement& e : s.steel) {
    ConvexShape box;
    box.kind = ConvexShape::Kind::kBox;
    box.box = {0.5 * (e.start_m + e.end_m), MemberAxes(e),
               Vector3d(0.5 * (e.end_m - e.start_m).norm(), 0.5 * e.width_m, 0.5 * e.depth_m)};
    best = std::min(best, to_shape(box));
  }
  for (const ClearancePart& q : m.parts()) {
    const bool obstacle = p.kind == PartKind::kLoad ? q.kind == PartKind::kBoom : q.crane >= 0 && q.crane != p.crane;
    if (!obstacle) continue;
    for (int k = 0; k < q.shape_count; ++k) best = std::min(best, to_shape(q.shapes[static_cast<size_t>(k)]));
  }
  return best;
}

// The shipped two-crane scenario with its 2,682-member frame moved next to the lift (first
// column row 4 to 25 m from the vessel's axis): the quadtree search finds what brute force finds.
TEST(ClearanceTest, QuadtreeSearchMatchesBruteForceWithin1e9m) {
  const Scenario shipped = config::LoadScenario(std::string(RIG_SOURCE_DIR) + "/configs/tailing_lift.yaml");
  int steel_nearest = 0;
  for (double y0 : {4.5, 6.0, 9.0, 14.0, 25.0}) {
    Scenario s = shipped;
    SteelFrameParams frame;
    frame.origin_m = Vector3d(-40.0, y0, 0.0);
    s.steel = GenerateSteelFrame(frame);
    Simulation sim(s);
    for (int round = 0; round < 3; ++round) {
      for (size_t p = 0; p < sim.clearance().parts().size(); ++p) {
        const Clearance& c = sim.clearance().clearances()[p];
        EXPECT_NEAR(c.distance_m, BruteForce(sim.clearance(), s, static_cast<int>(p)), 1e-9)
            << sim.clearance().parts()[p].name << " with the frame at y = " << y0 << " m, round " << round;
        steel_nearest += c.obstacle == ObstacleKind::kSteel;
      }
      ASSERT_TRUE(testing::StepFor(&sim, 0.2)) << sim.stop_reason();
    }
  }
  EXPECT_GT(steel_nearest, 20) << "the frame must be nearest for many parts";
}

}  // namespace
}  // namespace rig::physics
