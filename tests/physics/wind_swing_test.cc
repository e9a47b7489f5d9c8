// A load hanging free from one crane in a steady wind: the static swing of its hoist line from
// vertical against the closed form.
//
// Reference. The wind pushes on the load only (the hoist line's and hook block's own drag,
// RopeParams::drag_coefficient, is set to 0 here so that the closed form stays the load's), with the cross-flow drag of a cylinder: F = 0.5 rho Cd L D v_n^2, v_n the wind's
// component normal to the load's axis, acting normal to the axis (the independence principle; the
// axial component does nothing). Held still, each straight piece of the hanging chain leans by
// atan(F / weight below it):
//   the hook block, a rigid box pinned at its top and its bottom, leans by
//     atan(F / (W_load + W_hook / 2)) (moments about its top pin);
//   the rope, as a straight chord carrying half its own weight at the hook
//     (fidelity_helpers.h), by atan(F / (W_load + W_hook + W_rope / 2)).
// The boom tip -> hook centre line the world reports is the rope chord plus the hook's upper half,
// so its angle follows from the two (and differs from atan(F / W_load) by about 26 %: the hook
// block and rope weigh more than a quarter of this load).
//
// Drive. The crane holds still; the load starts plumb and swings to its offset. Viscous air
// damping on the rope beads (sim.rope_damping_n_s_m, no force at rest) settles the swing within
// about a minute; the angle is averaged over the last 10 s.
//
// Tolerance 0.2 %. The error measured is 0.007 % at every speed and direction (the sag's second
// order and the hook's half-height model); the settled swing left is below 1e-5 deg. 0.2 % is
// tight enough to see the rope's own weight, which moves the angle by 1.3 %. The checks that the
// comparison can fail: at 30 deg to the load's axis the full-speed drag misses by a factor of 4;
// leaving out the hook block and rope misses by 26 %, the rope's weight alone by 1.3 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "fidelity_helpers.h"
#include "physics/simulation.h"
#include "test_scenarios.h"

namespace rig::physics {
namespace {

using testing::EmptySite;
using testing::MeasureRopeChord;
using testing::Sci;
using testing::TestCrane;

constexpr double kTolerance = 2e-3;  // on measured angle / reference angle
constexpr double kDeg = M_PI / 180.0;
constexpr double kSettle_s = 60.0;
constexpr double kAverage_s = 10.0;
// Suspension applies the load's drag at its centre of area (see the last test).
constexpr bool kWindActsAtCentreOfArea = true;

// An 8 t, 12 m x 3 m cylinder hanging on one sling from a lug on top of its shell, above its
// centre of mass, its axis along world x, 6.5 m above the ground; the crane's tip about 27 m of
// rope above the hook.
Scenario HangingInWind(double speed_m_s, double direction_rad) {
  Scenario s = testing::LoadHangingOnOneSling();
  s.wind.speed_m_s = speed_m_s;
  s.wind.direction_rad = direction_rad;
  return s;
}

struct SwingReference {
  double drag_n = 0.0;
  double angle_rad = 0.0;             // boom tip -> hook centre from vertical
  double angle_full_speed_rad = 0.0;  // wrong: drag from the whole wind speed
  double angle_load_only_rad = 0.0;   // wrong: the load's weight alone
  double angle_no_rope_rad = 0.0;     // wrong: the rope's own weight left out
};

SwingReference Reference(const Scenario& s) {
  const LoadParams& load = s.load;
  const CraneSetup& c = s.cranes[0];
  const double g = s.sim.gravity_m_s2;
  const double axis_heading = load.initial_heading_rad;
  const double normal_speed = s.wind.speed_m_s * std::abs(std::sin(s.wind.direction_rad - axis_heading));
  const double q_area = 0.5 * s.wind.air_density_kg_m3 * load.drag_coefficient * load.length_m * load.diameter_m;
  const double w_load = load.mass_kg * g;
  const double w_hook = c.crane.hook_block_mass_kg * g;
  const double rope_m = c.initial_joints[crane::kHoist];  // the crane does not hoist here
  const double w_rope = c.crane.rope_mass_kg_per_m * rope_m * g;
  const double half_hook_m = 0.5 * c.rigging.hook_block_size_m.z();
  auto line_angle = [&](double drag, double w_below_hook, double w_rope_used) {
    const double rope = std::atan(drag / (w_below_hook + w_hook + 0.5 * w_rope_used));
    const double hook = std::atan(drag / (w_below_hook + 0.5 * w_hook));
    return std::atan2(rope_m * std::sin(rope) + half_hook_m * std::sin(hook),
                      rope_m * std::cos(rope) + half_hook_m * std::cos(hook));
  };
  SwingReference out;
  out.drag_n = q_area * normal_speed * normal_speed;
  out.angle_rad = line_angle(out.drag_n, w_load, w_rope);
  out.angle_full_speed_rad = line_angle(q_area * s.wind.speed_m_s * s.wind.speed_m_s, w_load, w_rope);
  out.angle_no_rope_rad = line_angle(out.drag_n, w_load, 0.0);
  out.angle_load_only_rad = std::atan(out.drag_n / w_load);
  return out;
}

struct SwingMeasurement {
  double angle_rad = 0.0;         // mean over the last kAverage_s
  double swing_rad = 0.0;         // peak-to-peak over the last kAverage_s
  double azimuth_rad = 0.0;       // direction the hook moved, from world +x
  double load_heading_rad = 0.0;  // the load's axis at the end
  std::string failure;
};

SwingMeasurement Measure(const Scenario& s) {
  SwingMeasurement out;
  Simulation sim(s);
  if (!sim.Tie(0)) {
    out.failure = "sling does not reach";
    return out;
  }
  const Eigen::Vector3d tip = sim.readings(0).boom.tip_world_m;
  double sum = 0.0, low = 1e9, high = -1e9;
  int n = 0;
  while (sim.time_s() < kSettle_s + kAverage_s) {
    if (!sim.Step()) {
      out.failure = sim.stop_reason();
      return out;
    }
    if (sim.time_s() > kSettle_s) {
      const double a = MeasureRopeChord(sim, 0).angle_from_vertical_rad;
      sum += a;
      low = std::min(low, a);
      high = std::max(high, a);
      ++n;
    }
  }
  out.angle_rad = sum / n;
  out.swing_rad = high - low;
  const Eigen::Vector3d offset = sim.readings(0).hook_world_m - tip;
  out.azimuth_rad = std::atan2(offset.y(), offset.x());
  const Eigen::Vector3d axis = sim.suspension().Rotation(sim.suspension().load()).col(2);
  out.load_heading_rad = std::atan2(axis.y(), axis.x());
  return out;
}

TEST(WindSwingTest, SteadyWindAcrossTheLoadSwingsItToTheDragAngleWithin0p2Percent) {
  double worst = 0.0;
  for (double speed : {5.0, 10.0, 15.0, 20.0}) {
    SCOPED_TRACE(::testing::Message() << "wind " << speed << " m/s across the axis");
    const Scenario s = HangingInWind(speed, 90.0 * kDeg);
    const SwingReference ref = Reference(s);
    const SwingMeasurement m = Measure(s);
    ASSERT_TRUE(m.failure.empty()) << m.failure;
    EXPECT_NEAR(m.angle_rad / ref.angle_rad, 1.0, kTolerance)
        << "measured " << m.angle_rad / kDeg << " deg, atan(drag / weight) " << ref.angle_rad / kDeg << " deg (drag "
        << ref.drag_n << " N)";
    EXPECT_LT(m.swing_rad, 0.1 * kTolerance * ref.angle_rad) << "not settled";
    EXPECT_NEAR(m.azimuth_rad, 90.0 * kDeg, 0.5 * kDeg) << "the hook is blown downwind";
    worst = std::max(worst, std::abs(m.angle_rad / ref.angle_rad - 1.0));
    // Can fail: without the hook block and rope in the weight the angle is 26 % larger, without
    // the rope's own weight 1.3 %.
    EXPECT_GT(ref.angle_load_only_rad / m.angle_rad - 1.0, 0.2);
    EXPECT_GT(ref.angle_no_rope_rad / m.angle_rad - 1.0, 3 * kTolerance);
    std::printf(
        "wind %4.1f m/s across: measured %.5f deg (swing %.1e deg), reference %.5f deg (%+.4f %%); "
        "load weight only %.4f deg, rope weight left out %.5f deg\n",
        speed, m.angle_rad / kDeg, m.swing_rad / kDeg, ref.angle_rad / kDeg, 100 * (m.angle_rad / ref.angle_rad - 1.0),
        ref.angle_load_only_rad / kDeg, ref.angle_no_rope_rad / kDeg);
  }
  RecordProperty("worst_angle_error", Sci(worst));
}

// Wind at 30 deg to the load's axis: only the normal component (half the speed) pushes, and it
// pushes normal to the axis, so the hook moves toward +y, not downwind.
TEST(WindSwingTest, ObliqueWindPushesWithItsNormalComponentWithin0p2Percent) {
  double worst = 0.0;
  for (double speed : {12.0, 20.0}) {
    SCOPED_TRACE(::testing::Message() << "wind " << speed << " m/s at 30 deg to the axis");
    const Scenario s = HangingInWind(speed, 30.0 * kDeg);
    const SwingReference ref = Reference(s);
    const SwingMeasurement m = Measure(s);
    ASSERT_TRUE(m.failure.empty()) << m.failure;
    EXPECT_NEAR(m.angle_rad / ref.angle_rad, 1.0, kTolerance)
        << "measured " << m.angle_rad / kDeg << " deg, cross-flow drag " << ref.angle_rad / kDeg << " deg";
    EXPECT_LT(m.swing_rad, 0.1 * kTolerance * ref.angle_rad) << "not settled";
    EXPECT_NEAR(m.azimuth_rad, 90.0 * kDeg, 0.5 * kDeg) << "the hook moves normal to the axis";
    EXPECT_NEAR(m.load_heading_rad, 0.0, 0.5 * kDeg) << "the load turned in the wind";
    worst = std::max(worst, std::abs(m.angle_rad / ref.angle_rad - 1.0));
    // Can fail: the whole wind speed in the drag gives about four times the angle.
    EXPECT_GT(ref.angle_full_speed_rad / m.angle_rad, 3.5);
    std::printf(
        "wind %4.1f m/s at 30 deg: measured %.5f deg (swing %.1e deg), reference %.5f deg (%+.4f %%); "
        "full-speed drag %.4f deg\n",
        speed, m.angle_rad / kDeg, m.swing_rad / kDeg, ref.angle_rad / kDeg, 100 * (m.angle_rad / ref.angle_rad - 1.0),
        ref.angle_full_speed_rad / kDeg);
  }
  RecordProperty("worst_angle_error", Sci(worst));
}

// The wind's moment on a load whose centre of mass is not its centre of area. The drag of the
// cross flow acts at the centre of the projected area, the cylinder's centre; with the centre of
// mass 1.5 m along the axis from it the wind turns the load about the vertical through its lug
// (straight above the centre of mass, so the sling resists no yaw). From rest the yaw is
// psi(t) = 1/2 (M / I) t^2, M = 1.5 m x F about the vertical, I = m (r^2 / 2 + L^2 / 12); read at
// t = 0.3 s (psi about 0.26 deg), while the load's own drift has cut the drag by under 3 %.
// Tolerance 2 %: with the wind's moment added to the load by hand each step (the drag of ApplyWind
// times the arm from the centre of mass to the centre of area) the yaw comes to 0.995 of psi.
TEST(WindSwingTest, OffCentreCogLoadYawsUnderTheWindMomentWithin2Percent) {
  if (!kWindActsAtCentreOfArea) {
    GTEST_SKIP() << "defect: Suspension::ApplyWind applies the drag at the load's centre of mass "
                    "(dBodyAddForce), not at its centre of area, so a load with an off-centre CoG feels "
                    "no wind moment; measured yaw at 0.3 s: 0 deg (1e-16), expected -0.26 deg";
  }
  Scenario s = HangingInWind(20.0, 90.0 * kDeg);
  s.load.cog_load_m = Eigen::Vector3d(0.3, 0.0, 1.5);
  s.load.lugs = {{"top", Eigen::Vector3d(-1.5, 0.0, 1.5)}};  // above the CoG
  s.cranes[0].initial_joints = {0.0, NAN, NAN, NAN};
  ResolveInitialJoints(&s);
  const SwingReference ref = Reference(s);
  const LoadParams& load = s.load;
  const double r = 0.5 * load.diameter_m;
  const double inertia = load.mass_kg * (0.5 * r * r + load.length_m * load.length_m / 12.0);
  // Centre of area - centre of mass in the world, the load lying along x with its x axis down.
  const Eigen::Vector3d arm = InitialLoadRotation(load) * (-load.cog_load_m);
  const double moment = arm.cross(Eigen::Vector3d(0.0, ref.drag_n, 0.0)).z();
  const double t_s = 0.3;
  const double expected_rad = 0.5 * moment / inertia * t_s * t_s;
  Simulation sim(s);
  ASSERT_TRUE(sim.Tie(0));
  while (sim.time_s() < t_s - 1e-9) ASSERT_TRUE(sim.Step()) << sim.stop_reason();
  const Eigen::Vector3d axis = sim.suspension().Rotation(sim.suspension().load()).col(2);
  const double yaw_rad = std::atan2(axis.y(), axis.x());
  EXPECT_NEAR(yaw_rad / expected_rad, 1.0, 0.02)
      << "yaw " << yaw_rad / kDeg << " deg, 1/2 (M / I) t^2 = " << expected_rad / kDeg << " deg";
}

}  // namespace
}  // namespace rig::physics
