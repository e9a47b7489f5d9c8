// The full dual-crane tailing lift of configs/tailing_lift.yaml driven by its plan: quasi-static
// load share against the statics of the lug geometry, the end state, determinism and exact
// save/restore.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>

#include "config/rig_config.h"
#include "physics/plan.h"
#include "physics/simulation.h"

namespace rig::physics {
namespace {

const std::string kScenario = std::string(RIG_SOURCE_DIR) + "/configs/tailing_lift.yaml";
const std::string kPlan = std::string(RIG_SOURCE_DIR) + "/configs/plans/tailing_lift.yaml";

struct ShareSample {
  double tilt_deg = 0.0;
  double measured_main_share = 0.0;  // main slings' vertical force / all slings' vertical force
  double statics_main_share = 0.0;   // force and moment balance with the slings' directions
  double plumb_main_share = 0.0;     // lever arms of the lugs, ropes assumed vertical
};

Eigen::Vector3d SlingSum(const Simulation& sim, int crane, Eigen::Vector3d* point) {
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), p = Eigen::Vector3d::Zero();
  const CraneRig& rig = sim.suspension().rig(crane);
  for (size_t s = 0; s < rig.slings.size(); ++s) {
    f += sim.suspension().SlingForceOnLoad_n(crane, static_cast<int>(s));
    p += sim.suspension().LugWorld_m(rig.lug_index[s]);
  }
  *point = p / static_cast<double>(rig.slings.size());
  return f;
}

ShareSample Sample(const Simulation& sim) {
  ShareSample out;
  out.tilt_deg = sim.load_tilt_rad() * 180.0 / M_PI;
  Eigen::Vector3d pm, pt;
  const Eigen::Vector3d fm = SlingSum(sim, 0, &pm), ft = SlingSum(sim, 1, &pt);
  out.measured_main_share = fm.z() / (fm.z() + ft.z());
  const Eigen::Vector3d cog = sim.load_cog_world_m();
  const Eigen::Vector3d um = fm.normalized(), ut = ft.normalized();
  const Eigen::Vector3d rm = pm - cog, rt = pt - cog;
  // Unknown tensions Tm, Tt along the measured directions: vertical balance against the weight
  // and zero moment about the centre of mass (about world y, the axis of the tailing rotation).
  Eigen::Matrix2d a;
  a << um.z(), ut.z(), rm.cross(um).y(), rt.cross(ut).y();
  const Eigen::Vector2d t = a.colPivHouseholderQr().solve(Eigen::Vector2d(sim.load_weight_n(), 0.0));
  out.statics_main_share = t(0) * um.z() / sim.load_weight_n();
  out.plumb_main_share = rt.x() / (rt.x() - rm.x());
  return out;
}

struct LiftRun {
  std::map<int, ShareSample> samples;  // by tilt threshold, deg
  double max_joint_error_lifted_m = 0.0;
  double final_tilt_deg = 0.0;
  double set_down_error_m = 1e9;
  double main_share_after_release = 0.0;
  bool completed = false;
  bool exploded = true;
  bool tail_released = false;
  std::string failure;
};

const LiftRun& RunFullLift() {
  static const LiftRun run = [] {
    LiftRun r;
    const Scenario scenario = config::LoadScenario(kScenario);
    const Plan plan = config::LoadPlan(kPlan, scenario);
    Simulation sim(scenario);
    PlanRunner runner(plan, sim);
    const int thresholds[] = {5, 15, 30, 45, 60, 75, 85};
    bool checked_release = false;
    while (runner.Update(&sim) && sim.Step()) {
      r.max_joint_error_lifted_m = sim.max_joint_error_m();
      const double tilt = sim.load_tilt_rad() * 180.0 / M_PI;
      for (int th : thresholds) {
        if (tilt >= th && !r.samples.count(th) && sim.readings(1).tied_slings > 0) r.samples[th] = Sample(sim);
      }
      // Once the tail has let go and the load has settled again, the main crane carries it all.
      if (!checked_release && sim.stats(1).released_at_s > 0 && sim.time_s() > sim.stats(1).released_at_s + 15.0) {
        Eigen::Vector3d p;
        r.main_share_after_release = SlingSum(sim, 0, &p).z() / sim.load_weight_n();
        checked_release = true;
      }
    }
    const auto& f = scenario.foundation;
    const Eigen::Vector3d bottom = sim.load_bottom_center_world_m();
    r.set_down_error_m = std::hypot(bottom.x() - f.center_m.x(), bottom.y() - f.center_m.y());
    r.final_tilt_deg = sim.load_tilt_rad() * 180.0 / M_PI;
    r.completed = !runner.failed() && runner.next_step() == plan.steps.size();
    r.failure = runner.failure() + sim.stop_reason();
    r.exploded = sim.stopped();
    r.tail_released = sim.readings(1).tied_slings == 0 && sim.stats(1).released_at_s > 0;
    return r;
  }();
  return run;
}

TEST(TailingLiftTest, QuasiStaticShareMatchesLugStaticsWithin1Percent) {
  const LiftRun& run = RunFullLift();
  ASSERT_EQ(run.samples.size(), 7u) << "the lift did not pass every tilt threshold: " << run.failure;
  for (const auto& [threshold, s] : run.samples) {
    EXPECT_NEAR(s.measured_main_share / s.statics_main_share, 1.0, 0.01)
        << "tilt " << s.tilt_deg << " deg: measured " << s.measured_main_share << ", statics "
        << s.statics_main_share;
    // Up to 60 deg the tail keeps its line within about a degree of plumb, so even the
    // plumb-rope lever arms come close; nearer vertical its line leans several degrees and the
    // horizontal pull carries moment (8 % at 75 deg, 13 % at 85 deg).
    if (threshold <= 60) {
      EXPECT_NEAR(s.measured_main_share / s.plumb_main_share, 1.0, 0.03)
          << "tilt " << s.tilt_deg << " deg: plumb statics " << s.plumb_main_share;
    }
  }
  // The share grows from about half (lugs near the ends) toward all of it as the vessel rises.
  EXPECT_NEAR(run.samples.at(5).measured_main_share, 0.5, 0.06);
  EXPECT_GT(run.samples.at(85).measured_main_share, 0.85);
  EXPECT_NEAR(run.main_share_after_release, 1.0, 0.01);
}

TEST(TailingLiftTest, FullPlanEndsVerticalOnTheFoundation) {
  const LiftRun& run = RunFullLift();
  EXPECT_TRUE(run.completed) << run.failure;
  EXPECT_FALSE(run.exploded) << run.failure;
  EXPECT_NEAR(run.final_tilt_deg, 90.0, 2.0);
  EXPECT_LT(run.set_down_error_m, 0.2);
  EXPECT_LT(run.max_joint_error_lifted_m, 1e-3);
  EXPECT_TRUE(run.tail_released);
}

// Runs the plan from a fresh simulation for `seconds` and returns the state hash.
uint64_t RunFor(const Scenario& scenario, const Plan& plan, double seconds) {
  Simulation sim(scenario);
  PlanRunner runner(plan, sim);
  while (sim.time_s() < seconds && runner.Update(&sim) && sim.Step()) {
  }
  return sim.StateHash();
}

TEST(DeterminismTest, SameScenarioAndPlanGiveTheSameStateHash) {
  const Scenario scenario = config::LoadScenario(kScenario);
  const Plan plan = config::LoadPlan(kPlan, scenario);
  const uint64_t a = RunFor(scenario, plan, 40.0);
  const uint64_t b = RunFor(scenario, plan, 40.0);
  EXPECT_EQ(Simulation::HashHex(a), Simulation::HashHex(b));
  EXPECT_NE(Simulation::HashHex(a), Simulation::HashHex(RunFor(scenario, plan, 39.0)));
}

TEST(SnapshotTest, RestoreContinuesBitIdentically) {
  const Scenario scenario = config::LoadScenario(kScenario);
  const Plan plan = config::LoadPlan(kPlan, scenario);
  Simulation sim(scenario);
  PlanRunner runner(plan, sim);
  crane::OperatorCommand cmd;
  cmd.hoist_up = 0.7;
  cmd.slew_left = 0.3;
  // Snapshots at several moments of the lift (on the saddles, lifting, tilted), each followed by
  // 3 s of driving, restored and driven again.
  for (double at_s : {5.0, 30.0, 60.0, 90.0}) {
    while (sim.time_s() < at_s && runner.Update(&sim) && sim.Step()) {
    }
    const SimState snapshot = sim.Save();
    const uint64_t at_snapshot = sim.StateHash();
    auto drive = [&] {
      for (int i = 0; i < 3000; ++i) {
        sim.SetCommand(0, cmd);
        ASSERT_TRUE(sim.Step()) << sim.stop_reason();
      }
    };
    // The hash covers the LMI's hook-load window and latches; the filtered readings must agree too.
    auto filtered = [&] {
      return std::array<double, 2>{sim.readings(0).lmi.filtered_hook_load_n, sim.readings(1).lmi.filtered_hook_load_n};
    };
    drive();
    const uint64_t after = sim.StateHash();
    const auto filtered_after = filtered();
    sim.Restore(snapshot);
    EXPECT_EQ(Simulation::HashHex(sim.StateHash()), Simulation::HashHex(at_snapshot)) << "at " << at_s << " s";
    drive();
    EXPECT_EQ(Simulation::HashHex(sim.StateHash()), Simulation::HashHex(after)) << "at " << at_s << " s";
    EXPECT_EQ(filtered(), filtered_after) << "at " << at_s << " s";
    sim.Restore(snapshot);  // carry on with the plan from the snapshot
  }
}

TEST(SnapshotTest, RestoreBringsBackReleasedRigging) {
  Scenario scenario = config::LoadScenario(kScenario);
  scenario.safety.release_max_load_share = 1.0;  // let go under load: this test is about restore
  Simulation sim(scenario);
  ASSERT_TRUE(sim.Tie(0));
  ASSERT_TRUE(sim.Tie(1));
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(sim.Step());
  const SimState tied = sim.Save();
  ASSERT_TRUE(sim.Release(1));
  EXPECT_EQ(sim.readings(1).tied_slings, 0);
  sim.Restore(tied);
  EXPECT_EQ(sim.readings(1).tied_slings, 1);
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(sim.Step());
  EXPECT_LT(sim.max_joint_error_m(), 1e-3);
}

// The release interlock: a crane's rigging is not let go while its slings carry the load. The
// tail carries about half of the lying vessel's weight (the reference is the lug statics: tail
// lug 14 m one side of the CoG, trunnions 13.5 m the other), far above the 5 % limit.
TEST(ReleaseInterlockTest, RefusedAboveTheShareLimitAllowedBelow) {
  Scenario scenario = config::LoadScenario(kScenario);
  Simulation sim(scenario);
  ASSERT_TRUE(sim.Tie(0));
  ASSERT_TRUE(sim.Tie(1));
  // Lift the vessel a little off its saddles: both cranes hoist for 6 s.
  for (int c = 0; c < 2; ++c) sim.SetCommand(c, crane::OperatorCommand{0, 0, 0, 1.0});
  for (int i = 0; i < 6000; ++i) ASSERT_TRUE(sim.Step());
  for (int c = 0; c < 2; ++c) sim.SetCommand(c, crane::OperatorCommand{});
  for (int i = 0; i < 4000; ++i) ASSERT_TRUE(sim.Step());
  const double share = sim.SlingShareOfLoad(1);
  const double lever_statics = 13.5 / (13.5 + 14.0);  // tail share of a level vessel, CoG at 0
  EXPECT_NEAR(share, lever_statics, 0.05) << "tail sling share vs the lug lever statics";
  EXPECT_FALSE(sim.Release(1)) << "rigging let go with " << 100 * share << " % of the load on it";
  EXPECT_EQ(sim.readings(1).tied_slings, 1);
  Simulation relaxed(scenario);  // same 5 % limit, the vessel still on its saddles
  ASSERT_TRUE(relaxed.Tie(1));
  EXPECT_TRUE(relaxed.Release(1)) << "a rope with no load on it may always be let go";
}

}  // namespace
}  // namespace rig::physics
