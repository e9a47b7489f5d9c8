// The elastic hoist line and slings against closed forms that read nothing of the simulation's
// joints or forces: what an engineer on site would measure (the hook's position under the boom
// tip, the load cell at the tip) against what the rope's drawing says.
//
// 1. Static stretch. A hook block hanging on L metres of line paid out stretches it by
//      delta = (W_hook L + w L^2 / 2) / (falls EA)
//    (w: the line's weight per metre, all falls together, so the tension grows from W_hook at the
//    hook to W_hook + w L at the tip). Measured as the tip-to-hook distance less the hook's half
//    height less the line paid out, after the hook was lowered to a new length and settled (so
//    the equilibrium is the dynamics', not the build's pre-stretch). Tolerance 1 %. The error
//    measured is below 0.001 %: the beads carry the line's weight at the middle of each piece,
//    and that sum is exact for a tension that grows linearly along the line. It can fail:
//    leaving out the line's weight misses by 6 % to 28 %, one fall (k = EA / L) by a factor of
//    falls.
// 2. Snatch. A 20 t load on the ground, its sling slack by 0.3 m, picked up at full hoist speed:
//    the peak hook load is a property of the rope's stiffness and the masses, not of dt: it must
//    agree within 5 % between dt = 1 ms and 0.5 ms (a rigid line gave 1/dt). The closed form of a
//    mass taken up by a spring pulled at v, F = W + v sqrt(k m) (k the rope and sling in series,
//    no damping), bounds it from above, within 20 % (damping and the hook's own mass take off a
//    few per cent).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "config/rig_config.h"
#include "fidelity_helpers.h"
#include "physics/plan.h"
#include "physics/simulation.h"
#include "test_scenarios.h"

namespace rig::physics {
namespace {

using testing::DampForStatics;
using testing::EmptySite;
using testing::LuffForRadius;
using testing::Sci;
using testing::StepFor;
using testing::TestCrane;

struct StretchCase {
  double rope_m;  // paid out once lowered
  double ea_n;    // of the wire
  int falls;
  double w_kg_m;  // line mass per metre, all falls
};

constexpr double kLowered_m = 2.0;  // the hook is lowered this far before the reading

Scenario HangingHook(const StretchCase& c) {
  Scenario s = EmptySite();
  CraneSetup crane = TestCrane("main", 15.0, 0.0);
  crane.crane.hook_block_mass_kg = 2000.0;
  crane.crane.rope_mass_kg_per_m = c.w_kg_m;
  crane.rope.wire_ea_n = c.ea_n;
  crane.rope.falls = c.falls;
  crane.initial_joints = {0.0, 0.0, LuffForRadius(crane.crane.geometry, 12.0), c.rope_m - kLowered_m};
  s.cranes.push_back(crane);
  DampForStatics(&s);
  return s;
}

TEST(RopeStretchTest, HangingHookStretchesByTensionTimesLengthOverFallsEAWithin1Percent) {
  const StretchCase cases[] = {{30.0, 5e6, 2, 30.0}, {12.0, 2e6, 4, 20.0}, {28.0, 1e7, 1, 40.0}};
  for (const StretchCase& c : cases) {
    const Scenario s = HangingHook(c);
    Simulation sim(s);
    crane::OperatorCommand lower;
    lower.hoist_up = -1.0;
    while (sim.control(0).joints.position[crane::kHoist] < c.rope_m - 0.05) {
      sim.SetCommand(0, lower);
      ASSERT_TRUE(sim.Step()) << sim.stop_reason();
      ASSERT_LT(sim.time_s(), 60.0);
    }
    crane::OperatorCommand inch;  // the last few centimetres at a creep, then stop
    while (sim.control(0).joints.position[crane::kHoist] < c.rope_m) {
      inch.hoist_up = -0.05;
      sim.SetCommand(0, inch);
      ASSERT_TRUE(sim.Step()) << sim.stop_reason();
    }
    sim.SetCommand(0, crane::OperatorCommand());
    std::string why;
    ASSERT_TRUE(StepFor(&sim, 20.0, &why)) << why;

    const double paid_m = sim.control(0).joints.position[crane::kHoist];
    const CraneReadings& r = sim.readings(0);
    const double half_hook_m = 0.5 * s.cranes[0].rigging.hook_block_size_m.z();
    const double measured_m = (r.boom.tip_world_m - r.hook_world_m).norm() - half_hook_m - paid_m;
    const double g = s.sim.gravity_m_s2, w_hook = s.cranes[0].crane.hook_block_mass_kg * g, w = c.w_kg_m * g;
    const double falls_ea = c.falls * c.ea_n;
    const double expected_m = (w_hook * paid_m + 0.5 * w * paid_m * paid_m) / falls_ea;
    const double no_rope_weight_m = w_hook * paid_m / falls_ea;
    const double one_fall_m = expected_m * c.falls;
    EXPECT_NEAR(measured_m / expected_m, 1.0, 0.01)
        << "L " << paid_m << " m, EA " << c.ea_n << " N, falls " << c.falls << ": measured " << measured_m
        << " m, closed form " << expected_m << " m";
    EXPECT_GT(std::abs(measured_m / no_rope_weight_m - 1.0), 0.03) << "the line's weight must show";
    if (c.falls > 1) {
      EXPECT_GT(std::abs(measured_m / one_fall_m - 1.0), 0.03);
    }
    std::printf("stretch L %.2f m EA %s N falls %d: measured %.5f m, closed form %.5f m (%+.3f %%), without the "
                "line's weight %.5f m\n",
                paid_m, Sci(c.ea_n).c_str(), c.falls, measured_m, expected_m, 100.0 * (measured_m / expected_m - 1.0),
                no_rope_weight_m);
  }
}

// A 20 t cylinder on the ground under the tip, its sling tied with the hook `slack_m` low.
Scenario LoadOnTheGround(double dt_s, double slack_m) {
  Scenario s = EmptySite();
  s.sim.dt_s = dt_s;
  s.load.mass_kg = 20000.0;
  s.load.length_m = 6.0;
  s.load.diameter_m = 2.0;
  s.load.initial_position_m = Eigen::Vector3d(0.0, 0.0, 1.0);
  s.load.lugs = {{"top", Eigen::Vector3d(-1.0, 0.0, 0.0)}};
  CraneSetup c = TestCrane("main", 15.0, 0.0);
  c.rigging.lugs = {"top"};
  s.cranes.push_back(c);
  ResolveInitialJoints(&s);
  s.cranes[0].initial_joints[crane::kHoist] += slack_m;
  return s;
}

struct Snatch {
  double peak_n = 0.0;
  double weight_n = 0.0;       // load + hook + line below the tip
  double closed_form_n = 0.0;  // W + v sqrt(k m)
  double lifted_m = 0.0;
};

Snatch PickUp(double dt_s) {
  const Scenario s = LoadOnTheGround(dt_s, 0.3);
  Simulation sim(s);
  EXPECT_TRUE(sim.Tie(0));
  crane::OperatorCommand up;
  up.hoist_up = 1.0;
  const double z0 = sim.load_cog_world_m().z();
  Snatch out;
  while (sim.time_s() < 8.0) {
    sim.SetCommand(0, up);
    EXPECT_TRUE(sim.Step()) << sim.stop_reason();
    if (sim.stopped()) break;
    out.peak_n = std::max(out.peak_n, sim.readings(0).hook_load_n);
  }
  out.lifted_m = sim.load_cog_world_m().z() - z0;
  const CraneSetup& c = s.cranes[0];
  const double g = s.sim.gravity_m_s2, rope_m = sim.control(0).joints.position[crane::kHoist];
  out.weight_n = (s.load.mass_kg + c.crane.hook_block_mass_kg + c.crane.rope_mass_kg_per_m * rope_m) * g;
  const double k_rope = c.rope.falls * c.rope.wire_ea_n / rope_m;
  const double k_sling = c.rigging.sling_ea_n / c.rigging.sling_length_m;
  const double k = 1.0 / (1.0 / k_rope + 1.0 / k_sling);
  out.closed_form_n = out.weight_n + c.crane.axes[crane::kHoist].max_speed * std::sqrt(k * s.load.mass_kg);
  return out;
}

TEST(SnatchTest, PeakHookLoadAgreesWithin5PercentBetween1msAnd0p5ms) {
  const Snatch coarse = PickUp(1e-3), fine = PickUp(5e-4);
  EXPECT_GT(coarse.lifted_m, 0.3) << "the load must have been picked up";
  EXPECT_NEAR(coarse.peak_n / fine.peak_n, 1.0, 0.05)
      << "peak " << coarse.peak_n << " N at 1 ms, " << fine.peak_n << " N at 0.5 ms";
  // A snatch, not a quasi-static lift: well above the weight, and below the undamped closed form.
  EXPECT_GT(fine.peak_n, 1.1 * fine.weight_n);
  EXPECT_LT(fine.peak_n, fine.closed_form_n * 1.02);
  EXPECT_GT(fine.peak_n, 0.8 * fine.closed_form_n);
  std::printf("snatch: peak %.1f kN at 1 ms, %.1f kN at 0.5 ms (%+.2f %%); weight %.1f kN, W + v sqrt(k m) %.1f kN\n",
              coarse.peak_n / 1e3, fine.peak_n / 1e3, 100.0 * (coarse.peak_n / fine.peak_n - 1.0),
              fine.weight_n / 1e3, fine.closed_form_n / 1e3);
}

// 3. The vibration case. A 156 t vessel with its centre of mass at (0.3, 0, 1.5) and the tail
//    lug at (-2.75, 0, -12) (the shipped lift otherwise), the tail crane's keep_plumb and
//    keep_clearance running, the main crane stopped at 60 deg of tilt (the tail then carries
//    about 40 % of the vessel; stopped at 80 deg, this vessel swings on to hang from the main
//    crane alone and the tail's slack sling carries nothing): the tail hook load, read at the
//    tip as the LMI reads it, must settle. Amplitude (half the range over 20 s) after 150 s below
//    2 % of its mean, and no larger than 20 s after the stop (it decays). With rigid links the
//    tail's followers pumped a 3-6 Hz mode to +/-19 % over the same time.
Scenario VibrationScenario() {
  Scenario s = config::LoadScenario(std::string(RIG_SOURCE_DIR) + "/configs/tailing_lift.yaml");
  s.steel.clear();  // none of it near the lift; only run time
  s.load.mass_kg = 156000.0;
  s.load.cog_load_m = Eigen::Vector3d(0.3, 0.0, 1.5);
  const int tail = 1;
  for (Lug& lug : s.load.lugs) {
    if (lug.name == "tail") lug.position_load_m = Eigen::Vector3d(-2.75, 0.0, -12.0);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int a : {crane::kSlew, crane::kLuff, crane::kHoist}) s.cranes[tail].initial_joints[a] = nan;
  ResolveInitialJoints(&s);
  return s;
}

const char kVibrationPlan[] = RIG_SOURCE_DIR "/tests/physics/data/vibration_plan.yaml";

TEST(VibrationCaseTest, TailHookLoadAmplitudeAfter150sBelow2PercentAndDecaying) {
  const Scenario s = VibrationScenario();
  const int tail = 1;
  const Plan plan = config::LoadPlan(kVibrationPlan, s);
  Simulation sim(s);
  PlanRunner runner(plan, sim);
  double stopped_s = -1.0;
  struct Window {
    double lo = 1e300, hi = -1e300, sum = 0.0;
    int n = 0;
    void Add(double v) { lo = std::min(lo, v), hi = std::max(hi, v), sum += v, ++n; }
    double Amplitude() const { return 0.5 * (hi - lo); }
    double Mean() const { return n > 0 ? sum / n : 0.0; }
  } early, late;
  while (runner.Update(&sim) && sim.Step()) {
    if (stopped_s < 0.0 && runner.next_step() == plan.steps.size()) stopped_s = sim.time_s();
    if (stopped_s < 0.0) continue;
    const double since_s = sim.time_s() - stopped_s, load_n = sim.readings(tail).hook_load_n;
    if (since_s >= 20.0 && since_s < 40.0) early.Add(load_n);
    if (since_s >= 130.0 && since_s < 150.0) late.Add(load_n);
    if (since_s >= 150.0) break;
  }
  ASSERT_FALSE(runner.failed()) << runner.failure();
  ASSERT_FALSE(sim.stopped()) << sim.stop_reason();
  ASSERT_GT(stopped_s, 0.0) << "the main crane never reached 80 deg";
  ASSERT_GT(late.n, 1000);
  const double late_pct = 100.0 * late.Amplitude() / late.Mean(), early_pct = 100.0 * early.Amplitude() / early.Mean();
  EXPECT_LT(late_pct, 2.0) << "tail hook load +/-" << late.Amplitude() / 1e3 << " kN about " << late.Mean() / 1e3
                           << " kN";
  EXPECT_LE(late.Amplitude(), early.Amplitude()) << "the oscillation grew";
  std::printf("vibration case: tail hook load %.1f kN, amplitude %.2f kN (%.3f %%) 20-40 s after the stop, %.2f kN "
              "(%.3f %%) 130-150 s after\n",
              late.Mean() / 1e3, early.Amplitude() / 1e3, early_pct, late.Amplitude() / 1e3, late_pct);
}

// The same vessel with the main crane stopped at 80 deg swings on to hang from the main crane alone,
// 1.3 m clear, its tail sling slack: the tail's keep_clearance must then stop paying out (it
// lowers nothing) instead of running the hook down (21 m of rope in 150 s before it did). It may
// follow the vessel down while its slings still pull (about 2 m in the first 50 s).
TEST(VibrationCaseTest, SlackTailStopsPayingOutWithin0p2mOverTheLast100s) {
  const Scenario s = VibrationScenario();
  const int tail = 1;
  std::string text;
  {
    std::ifstream in(kVibrationPlan);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string from = "{when: tilt_above_deg, value: 60.0", to = "{when: tilt_above_deg, value: 80.0";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), to);
  const std::string path = ::testing::TempDir() + "/vibration_plan_80deg.yaml";
  std::ofstream(path) << text;
  const Plan plan = config::LoadPlan(path, s);
  Simulation sim(s);
  PlanRunner runner(plan, sim);
  double stopped_s = -1.0, rope_at_stop_m = 0.0, rope_at_50s_m = -1.0;
  while (runner.Update(&sim) && sim.Step()) {
    const double rope_m = sim.control(tail).joints.position[crane::kHoist];
    if (stopped_s < 0.0 && runner.next_step() == plan.steps.size()) {
      stopped_s = sim.time_s();
      rope_at_stop_m = rope_m;
    }
    if (stopped_s >= 0.0 && rope_at_50s_m < 0.0 && sim.time_s() - stopped_s >= 50.0) rope_at_50s_m = rope_m;
    if (stopped_s >= 0.0 && sim.time_s() - stopped_s >= 150.0) break;
  }
  ASSERT_FALSE(runner.failed()) << runner.failure();
  ASSERT_FALSE(sim.stopped()) << sim.stop_reason();
  ASSERT_GT(rope_at_50s_m, 0.0);
  // While the vessel swings on toward vertical the tail follows it down (its slings still pull);
  // once they are slack the rope must stand still.
  const double rope_m = sim.control(tail).joints.position[crane::kHoist];
  EXPECT_LT(rope_m - rope_at_50s_m, 0.2) << "the tail kept paying out into slack slings";
  EXPECT_GT(sim.load_clearance_m(), 0.5) << "the vessel must still hang clear";
  std::printf("slack tail: paid out %.2f m in the first 50 s after the stop, %.3f m in the next 100 s; clearance "
              "%.2f m, tilt %.1f deg\n",
              rope_at_50s_m - rope_at_stop_m, rope_m - rope_at_50s_m, sim.load_clearance_m(),
              sim.load_tilt_rad() * 180.0 / M_PI);
}

// 4. Free swing under air drag. A light, bulky load (1 t, 10 m x 4 m, lying level) swings across
//    its axis under a light hook (200 kg) and line (2 kg/m); the line's and hook's own drag is
//    off, so the load's cross-flow drag F = 1/2 rho Cd L D v|v| is all that dissipates (the
//    line's material damping acts along it, not across). Energy lost per cycle at amplitude A
//    (v = A omega cos omega t): (4/3) rho Cd L D A^3 omega^2; with the swing's energy
//    1/2 m_eff omega^2 A^2 that makes 1/A grow by (4/3) rho Cd L D / m_eff per cycle, a
//    straight line in the cycle count. m_eff: the load plus the hook and line weighted by the
//    square of their share of the load's swing (the hook at l_hook / l_load, the line's mass at
//    a third of it). Measured: the slope of 1/A over six cycles from the load's turning points,
//    after a slew sets it swinging. Tolerance 10 % (the load also pitches a little, the chain is
//    not one rigid pendulum); measured 0.3 %. It can fail: the end-on area (pi D^2 / 4) gives a
//    slope 3 times smaller, a swing that kept its energy a slope of 0.
TEST(FreeSwingTest, AmplitudeDecaysAsQuadraticAirDragPredictsWithin10Percent) {
  Scenario s = EmptySite();
  s.load.mass_kg = 1000.0;
  s.load.length_m = 10.0;
  s.load.diameter_m = 4.0;
  s.load.drag_coefficient = 0.8;
  s.load.initial_position_m = Eigen::Vector3d(0.0, 0.0, 8.0);
  s.load.lugs = {{"top", Eigen::Vector3d(-2.0, 0.0, 0.0)}};
  CraneSetup c = TestCrane("main", 15.0, 0.0);
  c.rigging.lugs = {"top"};
  c.crane.hook_block_mass_kg = 200.0;
  c.crane.rope_mass_kg_per_m = 2.0;
  c.rope.drag_coefficient = 0.0;
  s.cranes.push_back(c);
  ResolveInitialJoints(&s);
  Simulation sim(s);
  ASSERT_TRUE(sim.Tie(0));
  crane::OperatorCommand slew;
  slew.slew_left = 1.0;
  for (int i = 0; i < 4000; ++i) {  // 4 s of slew, then the crane stands still
    sim.SetCommand(0, slew);
    ASSERT_TRUE(sim.Step()) << sim.stop_reason();
  }
  sim.SetCommand(0, crane::OperatorCommand());
  std::string why;
  ASSERT_TRUE(StepFor(&sim, 5.0, &why)) << why;  // the slew's deceleration is over
  const Eigen::Vector3d tip = sim.readings(0).boom.tip_world_m;
  const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(tip - Eigen::Vector3d(15.0, 0.0, 0.0)).normalized();
  std::vector<double> peaks;  // |offset| at each turning point
  double prev = (sim.load_cog_world_m() - tip).dot(across), prev_rate = 0.0;
  while (peaks.size() < 13 && sim.time_s() < 200.0) {
    ASSERT_TRUE(sim.Step()) << sim.stop_reason();
    const double y = (sim.load_cog_world_m() - tip).dot(across), rate = y - prev;
    if (prev_rate != 0.0 && (rate > 0.0) != (prev_rate > 0.0)) peaks.push_back(std::abs(prev));
    prev = y;
    prev_rate = rate;
  }
  ASSERT_EQ(peaks.size(), 13u);
  // 1/A per cycle (two turning points), least squares over the 12 half-cycles.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const int n = static_cast<int>(peaks.size());
  for (int i = 0; i < n; ++i) {
    const double x = 0.5 * i, y = 1.0 / peaks[i];
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double rho = s.wind.air_density_kg_m3, cd = s.load.drag_coefficient;
  const double l_load = (tip - sim.load_cog_world_m()).norm();
  const double l_hook = (tip - sim.readings(0).hook_world_m).norm();
  const double rope_kg = c.crane.rope_mass_kg_per_m * sim.control(0).joints.position[crane::kHoist];
  const double share = l_hook / l_load;
  const double m_eff = s.load.mass_kg + c.crane.hook_block_mass_kg * share * share + rope_kg * share * share / 3.0;
  const double expected = 4.0 / 3.0 * rho * cd * s.load.length_m * s.load.diameter_m / m_eff;
  const double end_on = 4.0 / 3.0 * rho * cd * M_PI * 0.25 * s.load.diameter_m * s.load.diameter_m / m_eff;
  EXPECT_NEAR(slope / expected, 1.0, 0.10) << "d(1/A)/cycle " << slope << " 1/m, quadratic drag " << expected;
  EXPECT_GT(std::abs(slope / end_on - 1.0), 0.3);
  std::printf("free swing: amplitude %.3f -> %.3f m over 6 cycles; d(1/A)/cycle %.4f 1/m, quadratic drag %.4f 1/m "
              "(%+.1f %%), end-on area %.4f 1/m\n",
              peaks.front(), peaks.back(), slope, expected, 100.0 * (slope / expected - 1.0), end_on);
}

}  // namespace
}  // namespace rig::physics
