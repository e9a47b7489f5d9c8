// The LMI holding a genuine, slowly growing overload in the full ODE simulation.
//
// The scenario is configs/tailing_lift.yaml with the vessel at 250 t and the main crane moved
// 6 m back (x0 = 35.5 m), so that it works at 22 m radius (chart 165 t gross). Both cranes are
// tied and run the shipped plan: the main crane hoists the top, the tail walks in under it. The
// main crane's share grows with the tilt (about half of the vessel lying, all of it upright), so
// its hook load climbs through 100 % of its chart at about 64 deg tilt at a few tenths of a
// per cent per second: the overload the main crane hoists itself into.
// Two changes keep the test about the main crane's 100 % cut-out:
// - the tail crane's chart is taken 1.5 times its own: the shipped 300 t class tail carries half
//   of 250 t at 12 m, 114 % of its chart, and would block its own hoist on the first lift;
// - the tandem rule is not enforced (safety.tandem_block off): 1.2 x the main crane's load is
//   over its chart from the start (85 % lying), so the tandem block would stop it long before.
// Why both cranes and not the main alone: alone, the main crane tilts the vessel about its tail
// saddle and carries a constant 40 % of it (68 % of the chart): it never hoists into overload.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "config/rig_config.h"
#include "physics/plan.h"
#include "physics/simulation.h"

namespace rig::physics {
namespace {

const std::string kScenario = std::string(RIG_SOURCE_DIR) + "/configs/tailing_lift.yaml";
const std::string kPlan = std::string(RIG_SOURCE_DIR) + "/configs/plans/tailing_lift.yaml";
constexpr double kSettle_s = 60.0;        // run on this long after the first block
constexpr double kStaticWindow_s = 10.0;  // the settled load: mean raw reading over the last 10 s

// window_s < 0: the scenario's LMI window (2 s). release_fraction < 0: its release (97 %).
Scenario OverloadScenario(double window_s = -1.0, double release_fraction = -1.0) {
  Scenario s = config::LoadScenario(kScenario);
  s.load.mass_kg = 250000.0;
  s.safety.tandem_block = false;
  for (auto& point : s.cranes[1].crane.load_chart) point.capacity_kg *= 1.5;
  crane::CraneParams& main = s.cranes[0].crane;
  main.geometry.x0_m += 6.0;
  if (window_s >= 0.0) main.lmi_filter_window_s = window_s;
  if (release_fraction >= 0.0) main.lmi_release_fraction = release_fraction;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.cranes[0].initial_joints = {0.0, nan, nan, nan};
  ResolveInitialJoints(&s);
  return s;
}

struct OverloadRun {
  double radius_m = 0.0;
  double first_block_s = -1.0;
  double rope_at_block_m = 0.0;
  double hoist_speed_at_block_m_s = 0.0;
  double shortening_after_block_m = 0.0;  // rope at the first block - shortest rope after it
  double max_decel_after_block_m_s2 = 0.0;
  double max_filtered_pct_after_block = 0.0;
  double max_raw_pct_after_block = 0.0;
  double settled_raw_pct = 0.0;  // mean over the last kStaticWindow_s
  double settled_load_speed_m_s = 1e9;
  crane::LmiState final_state = crane::LmiState::kOk;
  int64_t switches = 0;
  double blocked_s = 0.0;
  std::string failure;
};

OverloadRun RunOverload(const Scenario& scenario) {
  OverloadRun run;
  const Plan plan = config::LoadPlan(kPlan, scenario);
  Simulation sim(scenario);
  PlanRunner runner(plan, sim);
  run.radius_m = sim.readings(0).boom.working_radius_m;
  const double dt = sim.dt_s();
  double min_rope = 1e9, raw_sum = 0.0, last_v = 0.0;
  int64_t raw_samples = 0;
  while (runner.Update(&sim) && sim.Step()) {
    const crane::LmiReading& lmi = sim.readings(0).lmi;
    const crane::JointState& q = sim.control(0).joints;
    if (run.first_block_s < 0.0) {
      if (lmi.state == crane::LmiState::kBlocking) {
        run.first_block_s = sim.time_s();
        run.rope_at_block_m = q.position[crane::kHoist];
        run.hoist_speed_at_block_m_s = q.velocity[crane::kHoist];
        last_v = q.velocity[crane::kHoist];
      }
      continue;
    }
    min_rope = std::min(min_rope, q.position[crane::kHoist]);
    run.max_decel_after_block_m_s2 =
        std::max(run.max_decel_after_block_m_s2, std::abs(q.velocity[crane::kHoist] - last_v) / dt);
    last_v = q.velocity[crane::kHoist];
    run.max_filtered_pct_after_block = std::max(run.max_filtered_pct_after_block, lmi.filtered_capacity_pct);
    run.max_raw_pct_after_block = std::max(run.max_raw_pct_after_block, lmi.capacity_pct);
    if (sim.time_s() > run.first_block_s + kSettle_s - kStaticWindow_s) {
      raw_sum += lmi.capacity_pct;
      ++raw_samples;
    }
    if (sim.time_s() >= run.first_block_s + kSettle_s) break;
  }
  run.shortening_after_block_m = run.rope_at_block_m - min_rope;
  run.settled_raw_pct = raw_samples > 0 ? raw_sum / static_cast<double>(raw_samples) : 0.0;
  run.settled_load_speed_m_s = sim.load_speed_m_s();
  run.final_state = sim.readings(0).lmi.state;
  run.switches = sim.stats(0).lmi_block_switches;
  run.blocked_s = sim.stats(0).lmi_blocked_s;
  run.failure = runner.failure() + sim.stop_reason();
  return run;
}

const OverloadRun& DefaultRun() {
  static const OverloadRun run = RunOverload(OverloadScenario());
  return run;
}

// Braking distance of the discrete axis from v at deceleration a: v^2 / (2 a), plus one step.
double BrakingLimit_m(double v_m_s, double a_m_s2, double dt_s) {
  return v_m_s * v_m_s / (2.0 * a_m_s2) + std::abs(v_m_s) * dt_s;
}

TEST(LmiOverloadTest, Vessel250tAt22mBlocksOnceAndStaysWithin1PctOfChart) {
  const OverloadRun& run = DefaultRun();
  ASSERT_NEAR(run.radius_m, 22.0, 0.01);
  ASSERT_GT(run.first_block_s, 0.0) << "the main crane never reached its chart: " << run.failure;
  EXPECT_TRUE(run.failure.empty()) << run.failure;
  EXPECT_LE(run.switches, 5) << "block / unblock switches";
  EXPECT_EQ(run.final_state, crane::LmiState::kBlocking) << "the block holds";
  EXPECT_NEAR(run.blocked_s, kSettle_s, 0.01) << "blocked from the first block on";
  EXPECT_LE(run.max_filtered_pct_after_block, 101.0) << "filtered reading after the first block";
  EXPECT_LT(run.settled_load_speed_m_s, 0.01) << "the vessel has settled";
  EXPECT_LE(run.settled_raw_pct, 101.0) << "static load, mean of the last " << kStaticWindow_s << " s";
  RecordProperty("switches", std::to_string(run.switches));
  RecordProperty("max_filtered_pct", std::to_string(run.max_filtered_pct_after_block));
  RecordProperty("max_raw_pct", std::to_string(run.max_raw_pct_after_block));
  RecordProperty("settled_pct", std::to_string(run.settled_raw_pct));
  std::printf(
      "first block at %.3f s; switches %lld; after it: filtered <= %.3f %%, raw <= %.3f %%; "
      "settled %.3f %% (load at %.4f m/s)\n",
      run.first_block_s, static_cast<long long>(run.switches), run.max_filtered_pct_after_block,
      run.max_raw_pct_after_block, run.settled_raw_pct, run.settled_load_speed_m_s);
}

TEST(LmiOverloadTest, RopeShortensAfterTheFirstBlockByAtMostTheBrakingDistancePlusOneStep) {
  const OverloadRun& run = DefaultRun();
  ASSERT_GT(run.first_block_s, 0.0) << run.failure;
  const crane::AxisLimits& hoist = OverloadScenario().cranes[0].crane.axes[crane::kHoist];
  ASSERT_LT(run.hoist_speed_at_block_m_s, 0.0) << "hoisting up when the block came";
  const double limit_m = BrakingLimit_m(run.hoist_speed_at_block_m_s, hoist.max_accel, 1e-3);
  EXPECT_LE(run.shortening_after_block_m, limit_m);
  // The hoist is not stopped at once: it brakes at its acceleration limit.
  EXPECT_LE(run.max_decel_after_block_m_s2, hoist.max_accel * (1.0 + 1e-9));
  EXPECT_GT(run.shortening_after_block_m, 0.9 * limit_m) << "it does brake, not stop instantly";
  std::printf("hoist at %.4f m/s when blocked: rope shortened %.5f m after it, limit v^2/2a + v dt = %.5f m\n",
              run.hoist_speed_at_block_m_s, run.shortening_after_block_m, limit_m);
}

// The same lift with the LMI as it was (raw reading, no release margin: cleared as soon as the
// reading drops below 100 %): braking unloads the rope by a / g, which clears the block, and the
// hoist creeps on in 1 ms spells. This is what the window and the release margin remove.
TEST(LmiOverloadTest, RawReadingWithoutReleaseMarginChattersOver1000Switches) {
  const OverloadRun run = RunOverload(OverloadScenario(0.0, 1.0));
  ASSERT_GT(run.first_block_s, 0.0) << run.failure;
  const crane::AxisLimits& hoist = OverloadScenario().cranes[0].crane.axes[crane::kHoist];
  EXPECT_GT(run.switches, 1000);
  EXPECT_GT(run.shortening_after_block_m, 3.0 * BrakingLimit_m(run.hoist_speed_at_block_m_s, hoist.max_accel, 1e-3));
  std::printf(
      "without window and margin: %lld switches, rope shortened %.4f m after the first block, "
      "settled at %.3f %%\n",
      static_cast<long long>(run.switches), run.shortening_after_block_m, run.settled_raw_pct);
}

// A snapshot while the hoist brakes after the block (window mid-ring, block latched, hoist still
// moving): save, drive 5 s, restore, drive again: the same state hash and the same LMI reading.
TEST(LmiOverloadTest, RestoreWhileBrakingAfterTheBlockContinuesBitIdentically) {
  const Scenario scenario = OverloadScenario();
  const Plan plan = config::LoadPlan(kPlan, scenario);
  Simulation sim(scenario);
  PlanRunner runner(plan, sim);
  double blocked_at = -1.0;
  while (runner.Update(&sim) && sim.Step()) {
    if (blocked_at < 0.0 && sim.readings(0).lmi.state == crane::LmiState::kBlocking) blocked_at = sim.time_s();
    if (blocked_at > 0.0 && sim.time_s() >= blocked_at + 0.3) break;
  }
  ASSERT_GT(blocked_at, 0.0) << runner.failure();
  ASSERT_LT(sim.control(0).joints.velocity[crane::kHoist], -0.05) << "still braking";
  const SimState snapshot = sim.Save();
  const uint64_t at_snapshot = sim.StateHash();
  struct After {
    uint64_t hash;
    double filtered_n;
    crane::LmiState state;
    int64_t switches;
  };
  auto drive = [&] {
    for (int i = 0; i < 5000; ++i) {
      sim.SetCommand(0, crane::OperatorCommand{0, 0, 0, 1.0});  // hoist up, into the block
      sim.SetCommand(1, crane::OperatorCommand{});
      EXPECT_TRUE(sim.Step()) << sim.stop_reason();
    }
    return After{sim.StateHash(), sim.readings(0).lmi.filtered_hook_load_n, sim.readings(0).lmi.state,
                 sim.stats(0).lmi_block_switches};
  };
  const After first = drive();
  sim.Restore(snapshot);
  EXPECT_EQ(Simulation::HashHex(sim.StateHash()), Simulation::HashHex(at_snapshot));
  EXPECT_EQ(sim.readings(0).lmi.state, crane::LmiState::kBlocking) << "the latch came back";
  const After second = drive();
  EXPECT_EQ(Simulation::HashHex(second.hash), Simulation::HashHex(first.hash));
  EXPECT_EQ(second.filtered_n, first.filtered_n);
  EXPECT_EQ(second.state, first.state);
  EXPECT_EQ(second.switches, first.switches);
  // The LMI's memory is part of the hashed state: a snapshot that differs in it alone hashes
  // differently.
  SimState edited = snapshot;
  edited.lmi[0].window.samples_n[7] += 1.0;
  sim.Restore(edited);
  EXPECT_NE(Simulation::HashHex(sim.StateHash()), Simulation::HashHex(at_snapshot));
  edited = snapshot;
  edited.lmi[0].overload_latched = false;
  sim.Restore(edited);
  EXPECT_NE(Simulation::HashHex(sim.StateHash()), Simulation::HashHex(at_snapshot));
}

}  // namespace
}  // namespace rig::physics
