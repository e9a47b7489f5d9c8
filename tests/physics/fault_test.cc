// Faults act in the physics, each against a number: a slipping hoist brake lowers the hook at the
// set speed; a wind fault swings a hanging load to drag / weight; its gusts follow the 1 - cos
// shape; ground settlement moves the boom tip by the tilt's geometry; a snapshot restores faults.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fidelity_helpers.h"
#include "physics/faults.h"
#include "physics/simulation.h"
#include "test_scenarios.h"

namespace rig::physics {
namespace {

using testing::EmptySite;
using testing::TestCrane;

// One crane, hook hanging free 5 m above the ground at (-10.5, 0), boom toward world -x.
Scenario HookHanging() {
  Scenario s = EmptySite();
  s.cranes.push_back(testing::CraneWithHookAt("main", 0.0));
  return s;
}

TEST(FaultTest, HoistBrakeSlipLowersTheHookAtTheSetSpeedWithin10Percent) {
  const Scenario s = HookHanging();
  Simulation sim(s);
  ASSERT_TRUE(testing::StepFor(&sim, 1.0));
  Fault slip;
  slip.kind = FaultKind::kHoistBrakeSlip;
  slip.crane = 0;
  slip.start_s = sim.time_s();
  slip.values[0] = 0.05;  // m/s
  sim.AddFault(slip);
  ASSERT_TRUE(testing::StepFor(&sim, 1.0));  // the hook's bounce as the slip starts dies down
  const double z0 = sim.readings(0).hook_world_m.z();
  ASSERT_TRUE(testing::StepFor(&sim, 4.0));
  const double speed = (z0 - sim.readings(0).hook_world_m.z()) / 4.0;
  EXPECT_NEAR(speed, 0.05, 0.005) << "hook speed down, m/s";
  // It ends after its duration: the brake grips and the rope stops at once.
  Fault brief = slip;
  brief.start_s = sim.time_s();
  brief.duration_s = 0.5;
  ASSERT_TRUE(sim.ClearFault(0));
  sim.AddFault(brief);
  ASSERT_TRUE(testing::StepFor(&sim, 0.6));
  const double stopped_at = sim.control(0).joints.position[crane::kHoist];
  ASSERT_TRUE(testing::StepFor(&sim, 1.0));
  EXPECT_EQ(sim.control(0).joints.position[crane::kHoist], stopped_at);
  slip.start_s = sim.time_s();
  sim.AddFault(slip);  // slipping again, as id 2
  // Hoisting overrides it: the trainee holds the load up.
  crane::OperatorCommand up;
  up.hoist_up = 0.5;
  sim.SetCommand(0, up);
  ASSERT_TRUE(testing::StepFor(&sim, 3.0));
  EXPECT_LT(sim.control(0).joints.velocity[crane::kHoist], 0.0) << "hoisting: the rope comes in";
  // Cleared: an idle hoist holds again.
  sim.SetCommand(0, crane::OperatorCommand{});
  ASSERT_TRUE(sim.ClearFault(2));
  ASSERT_TRUE(testing::StepFor(&sim, 3.0));
  const double rope = sim.control(0).joints.position[crane::kHoist];
  ASSERT_TRUE(testing::StepFor(&sim, 2.0));
  EXPECT_EQ(sim.control(0).joints.position[crane::kHoist], rope);
}

TEST(FaultTest, GustFollowsTheOneMinusCosineShape) {
  Fault w;
  w.kind = FaultKind::kWind;
  w.start_s = 10.0;
  w.values = {8.0, 0.0, 6.0, 4.0};  // 8 m/s, +x, gusts of 6 m/s over 4 s
  w.period_s = 20.0;
  EXPECT_EQ(WindFaultSpeed_m_s(w, 9.99), 0.0);
  EXPECT_DOUBLE_EQ(WindFaultSpeed_m_s(w, 10.0), 8.0);
  EXPECT_NEAR(WindFaultSpeed_m_s(w, 11.0), 8.0 + 3.0, 1e-12);  // a quarter of the gust: half its rise
  EXPECT_NEAR(WindFaultSpeed_m_s(w, 12.0), 14.0, 1e-12);       // the peak, mid-gust
  EXPECT_DOUBLE_EQ(WindFaultSpeed_m_s(w, 15.0), 8.0);          // between gusts: steady
  EXPECT_NEAR(WindFaultSpeed_m_s(w, 32.0), 14.0, 1e-12);       // the next gust's peak
  w.duration_s = 25.0;
  EXPECT_EQ(WindFaultSpeed_m_s(w, 35.0), 0.0);
  EXPECT_EQ(FaultProblem(w, 1), "");
  w.period_s = 2.0;
  EXPECT_NE(FaultProblem(w, 1), "") << "gusts overlapping their own period";
}

// An 8 t, 12 m x 3 m vessel hanging on one sling, axis along x; a 10 m/s wind fault toward +y,
// acting from t = 1 s. Reference: the chain leans by atan(drag / weight below each piece), with
// the drag 0.5 rho Cd L D v^2 of the load alone (the line's own drag set to 0); the tip -> hook
// line is the rope chord and the hook's upper half (wind_swing_test.cc derives it).
TEST(FaultTest, WindFaultSwingsAHangingLoadToDragOverWeightWithin0p5Percent) {
  const Scenario s = testing::LoadHangingOnOneSling();
  const CraneSetup& c = s.cranes[0];
  Simulation sim(s);
  ASSERT_TRUE(sim.Tie(0));
  Fault wind;
  wind.kind = FaultKind::kWind;
  wind.start_s = 1.0;
  wind.values = {10.0, M_PI / 2, 0.0, 0.0};
  sim.AddFault(wind);
  double sum = 0.0;
  int n = 0;
  while (sim.time_s() < 70.0) {
    ASSERT_TRUE(sim.Step()) << sim.stop_reason();
    if (sim.time_s() > 60.0) {
      sum += testing::MeasureRopeChord(sim, 0).angle_from_vertical_rad;
      ++n;
    }
  }
  const double g = s.sim.gravity_m_s2;
  const double drag = 0.5 * 1.225 * 0.8 * 12.0 * 3.0 * 10.0 * 10.0;
  const double w_load = 8000.0 * g, w_hook = c.crane.hook_block_mass_kg * g;
  const double rope_m = s.cranes[0].initial_joints[crane::kHoist];
  const double w_rope = c.crane.rope_mass_kg_per_m * rope_m * g;
  const double half_hook = 0.5 * c.rigging.hook_block_size_m.z();
  const double rope = std::atan(drag / (w_load + w_hook + 0.5 * w_rope)), hook = std::atan(drag / (w_load + 0.5 * w_hook));
  const double reference = std::atan2(rope_m * std::sin(rope) + half_hook * std::sin(hook),
                                      rope_m * std::cos(rope) + half_hook * std::cos(hook));
  const double measured = sum / n;
  std::printf("wind fault swing: %.4f deg measured, %.4f deg reference\n", measured * 180 / M_PI, reference * 180 / M_PI);
  EXPECT_NEAR(measured / reference, 1.0, 5e-3);
  EXPECT_GT(sim.readings(0).hook_world_m.y(), 0.1) << "the load swings downwind (+y)";
}

// Slew brake failure. The load of LoadHangingOnOneSling in a 10 m/s wind toward +y, across the
// load's axis and the boom (both along x): in the settled swing the line pulls the tip sideways
// by the load's whole drag F = 0.5 rho Cd L D v^2 (the line has no drag of its own), and the boom
// tip stands at radius R along -x from the slew axis, so the torque about the slew axis is
// M = (r x F).z = -R F (counter-clockwise positive, the slew joint's sense). With the brake
// failed to a residual resistance c the crane turns at M / c. c = 1e8 N m s / rad keeps the turn
// slow (about 3e-4 rad/s: the tip moves 5 mm/s, the swing it excites is under 1 % of the offset),
// so the geometry stays that of the reference. Tolerance 3 %: the swing left after 60 s of
// settling and the tip's 1 % change of lever while turning.
TEST(FaultTest, FailedSlewBrakeTurnsTheCraneAtSideTorqueOverResistanceWithin3Percent) {
  const Scenario s = testing::LoadHangingOnOneSling();
  Simulation sim(s);
  ASSERT_TRUE(sim.Tie(0));
  Fault wind;
  wind.kind = FaultKind::kWind;
  wind.values = {10.0, M_PI / 2, 0.0, 0.0};
  sim.AddFault(wind);
  ASSERT_TRUE(testing::StepFor(&sim, 60.0));
  const double slew0 = sim.control(0).joints.position[crane::kSlew];
  ASSERT_TRUE(testing::StepFor(&sim, 1.0));
  EXPECT_EQ(sim.control(0).joints.position[crane::kSlew], slew0) << "the good brake holds against the side load";
  Fault brake;
  brake.kind = FaultKind::kSlewBrake;
  brake.crane = 0;
  brake.start_s = sim.time_s();
  brake.duration_s = 3.0;
  brake.values[0] = 1e8;  // N m s / rad
  sim.AddFault(brake);
  ASSERT_TRUE(testing::StepFor(&sim, 0.5));
  const double q0 = sim.control(0).joints.position[crane::kSlew];
  ASSERT_TRUE(testing::StepFor(&sim, 2.0));
  const double rate = (sim.control(0).joints.position[crane::kSlew] - q0) / 2.0;
  const double drag_n = 0.5 * 1.225 * 0.8 * 12.0 * 3.0 * 10.0 * 10.0;
  const crane::BoomPose pose = crane::ComputeBoomPose(s.cranes[0].crane.geometry, sim.control(0).joints.position);
  const double lever_m = (pose.tip_world_m - pose.slew_axis_world_m).head<2>().norm();
  const double expected = -lever_m * drag_n / 1e8;
  std::printf("slew drift: %.4e rad/s measured, %.4e rad/s = -R F / c (R %.2f m, F %.0f N)\n", rate, expected, lever_m,
              drag_n);
  EXPECT_NEAR(rate / expected, 1.0, 0.03);
  ASSERT_TRUE(testing::StepFor(&sim, 1.0));  // the fault ends: the brake holds at once
  const double held = sim.control(0).joints.position[crane::kSlew];
  ASSERT_TRUE(testing::StepFor(&sim, 1.0));
  EXPECT_EQ(sim.control(0).joints.position[crane::kSlew], held);
  EXPECT_EQ(sim.control(0).joints.velocity[crane::kSlew], 0.0);
}

// Engine stall: every motion stops at once while it acts, whatever the sticks say.
TEST(FaultTest, EngineStallStopsEveryMotionWhileItActs) {
  const Scenario s = HookHanging();
  Simulation sim(s);
  crane::OperatorCommand up;
  up.hoist_up = 1.0;
  up.slew_left = 1.0;
  sim.SetHeld(0, false);
  sim.SetCommand(0, up);
  ASSERT_TRUE(testing::StepFor(&sim, 1.0));
  ASSERT_NE(sim.control(0).joints.velocity[crane::kHoist], 0.0);
  Fault stall;
  stall.kind = FaultKind::kEngineStall;
  stall.crane = 0;
  stall.start_s = sim.time_s();
  stall.duration_s = 2.0;
  sim.AddFault(stall);
  ASSERT_TRUE(testing::StepFor(&sim, 0.01));
  const auto q = sim.control(0).joints.position;
  ASSERT_TRUE(testing::StepFor(&sim, 1.5));
  EXPECT_EQ(sim.control(0).joints.position, q);
  for (double v : sim.control(0).joints.velocity) EXPECT_EQ(v, 0.0);
  ASSERT_TRUE(testing::StepFor(&sim, 1.0));  // the stall is over: the simulation moves again (the
  EXPECT_NE(sim.control(0).joints.position, q);  // neutral-start interlock is physics-proc's)
}

// Settlement rolls the crane about the world x axis through its base: the tip, h above the base
// and at radius r along -x, moves sideways by h sin(tilt) and down by h (1 - cos(tilt)) (and not
// along x at all).
TEST(FaultTest, GroundSettlementMovesTheTipByTheTiltGeometryWithin1mm) {
  const Scenario s = HookHanging();
  Simulation sim(s);
  const Eigen::Vector3d tip0 = sim.readings(0).boom.tip_world_m;
  const double h = tip0.z() - sim.readings(0).boom.slew_axis_world_m.z();
  Fault settle;
  settle.kind = FaultKind::kGroundSettlement;
  settle.crane = 0;
  settle.start_s = 0.0;
  settle.values = {1.5 * M_PI / 180.0, 10.0, 0.0, 0.0};  // 1.5 deg over 10 s about world x
  sim.AddFault(settle);
  ASSERT_TRUE(testing::StepFor(&sim, 5.0));
  const double half = 0.75 * M_PI / 180.0;  // halfway through the ramp
  EXPECT_NEAR(sim.readings(0).boom.tip_world_m.y() - tip0.y(), -h * std::sin(half), 1e-3);
  ASSERT_TRUE(testing::StepFor(&sim, 10.0));
  const double tilt = 1.5 * M_PI / 180.0;
  const Eigen::Vector3d d = sim.readings(0).boom.tip_world_m - tip0;
  EXPECT_NEAR(d.y(), -h * std::sin(tilt), 1e-3) << "sideways, m";
  EXPECT_NEAR(d.z(), -h * (1.0 - std::cos(tilt)), 1e-3) << "down, m";
  EXPECT_NEAR(d.x(), 0.0, 1e-6);
  // The hook follows its tip (it hangs plumb below it again once the swing is damped).
  EXPECT_NEAR(sim.readings(0).hook_world_m.y(), sim.readings(0).boom.tip_world_m.y(), 0.5);
}

// A second settlement about another axis, starting later, does not move the tip until it starts
// (each tilt turns about its own axis); one cleared before it starts never tilts; a ramp faster
// than 0.5 deg/s and a start in the past are refused.
TEST(FaultTest, SettlementsComposeAndRefuseJumps) {
  const Scenario s = HookHanging();
  Simulation sim(s);
  Fault a;
  a.kind = FaultKind::kGroundSettlement;
  a.crane = 0;
  a.values = {1.0 * M_PI / 180.0, 2.0, 0.0, 0.0};
  sim.AddFault(a);
  ASSERT_TRUE(testing::StepFor(&sim, 3.0));
  Fault b = a;
  b.start_s = 10.0;
  b.values = {1.0 * M_PI / 180.0, 2.0, M_PI / 2, 0.0};  // about world y, from 10 s
  sim.AddFault(b);
  const Eigen::Vector3d tip = sim.readings(0).boom.tip_world_m;
  ASSERT_TRUE(sim.Step());
  EXPECT_LT((sim.readings(0).boom.tip_world_m - tip).norm(), 1e-9) << "the later settlement moved the tip early";
  Fault c = a;
  c.start_s = 20.0;
  c.values = {2.0 * M_PI / 180.0, 0.0, 0.0, 0.0};
  EXPECT_THROW(sim.AddFault(c), std::invalid_argument) << "an instant 2 deg tilt";
  c.values[1] = 4.0;
  const int id = sim.AddFault(c);
  ASSERT_TRUE(sim.ClearFault(id));  // cleared before it starts
  EXPECT_EQ(SettlementTilt_rad(sim.faults()[static_cast<size_t>(id)], 30.0), 0.0);
  Fault past = a;
  past.start_s = 1.0;
  EXPECT_THROW(sim.AddFault(past), std::invalid_argument);
}

// A snapshot holds the faults: restored, the same steps give the same state hash.
TEST(FaultTest, SnapshotRestoresFaultsBitExactly) {
  const Scenario s = HookHanging();
  Simulation sim(s);
  Fault slip;
  slip.kind = FaultKind::kHoistBrakeSlip;
  slip.crane = 0;
  slip.start_s = 0.5;
  slip.values[0] = 0.1;
  sim.AddFault(slip);
  ASSERT_TRUE(testing::StepFor(&sim, 0.3));
  const SimState snapshot = sim.Save();
  ASSERT_TRUE(testing::StepFor(&sim, 2.0));
  const uint64_t first = sim.StateHash();
  sim.Restore(snapshot);
  ASSERT_TRUE(testing::StepFor(&sim, 2.0));
  EXPECT_EQ(sim.StateHash(), first);
  // A fault the simulation refuses names its reason.
  Fault bad = slip;
  bad.crane = 3;
  EXPECT_THROW(sim.AddFault(bad), std::invalid_argument);
}

TEST(FaultTextTest, DescribeFaultValuesInDisplayUnits) {
  Fault wind;
  wind.kind = FaultKind::kWind;
  wind.values = {12.0, 1.5 * M_PI, 6.0, 8.0};
  EXPECT_EQ(DescribeFaultValues(wind), "12.0 m/s toward 270 deg, gusts +6.0 m/s over 8.0 s");
  wind.values[2] = 0.0;
  EXPECT_EQ(DescribeFaultValues(wind), "12.0 m/s toward 270 deg");
  Fault latency;
  latency.kind = FaultKind::kCommandLatency;
  latency.values[0] = 0.3;
  EXPECT_EQ(DescribeFaultValues(latency), "300 ms");
  Fault stuck;
  stuck.kind = FaultKind::kStuckControl;
  stuck.values = {3.0, -0.6, 0.0, 0.0};
  EXPECT_EQ(DescribeFaultValues(stuck), "hoist stick at -0.60");
  Fault lmi;
  lmi.kind = FaultKind::kLmiSensor;
  EXPECT_EQ(DescribeFaultValues(lmi), "reading frozen");
  lmi.values = {1.0, 1.5, 0.0, 0.0};
  EXPECT_EQ(DescribeFaultValues(lmi), "reading x 1.50");
  Fault settle;
  settle.kind = FaultKind::kGroundSettlement;
  settle.values = {1.5 * M_PI / 180.0, 20.0, 0.0, 0.0};
  EXPECT_EQ(DescribeFaultValues(settle), "1.50 deg over 20 s");
  Fault stall;
  stall.kind = FaultKind::kEngineStall;
  EXPECT_EQ(DescribeFaultValues(stall), "");
}

}  // namespace
}  // namespace rig::physics
