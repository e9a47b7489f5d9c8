// ConsolePlanWorld: every query answered from a hand-built world state, controls only for the
// own crane, and a whole plan run against a toy site in which the partner crane is moved by
// "its own console" (the test), so that a `reached` on both cranes waits for the partner.
#include "console/console_plan_world.h"

#include <gtest/gtest.h>

#include <cmath>

#include "physics/plan.h"
#include "test_world.h"

namespace rig::console {
namespace {

using testing::TwoCraneScenario;
using testing::WorldState;

TEST(ConsolePlanWorldTest, QueriesComeFromTheWorldStateAndTheScenario) {
  const physics::Scenario scenario = TwoCraneScenario();
  ConsolePlanWorld world(scenario, 0);
  EXPECT_FALSE(world.has_world_state());
  EXPECT_EQ(world.time_s(), 0.0);
  EXPECT_EQ(world.joints(1).position[crane::kHoist], 0.0);  // zeros before the first state

  auto w = WorldState(12.5);
  std::swap(w.cranes[0], w.cranes[1]);  // found by crane_index, not position
  world.SetWorldState(w);
  EXPECT_TRUE(world.has_world_state());
  EXPECT_DOUBLE_EQ(world.time_s(), 12.5);
  EXPECT_EQ(world.crane_count(), 2);
  EXPECT_EQ(world.CraneIndex("main"), 0);
  EXPECT_EQ(world.CraneIndex("tail"), 1);
  EXPECT_EQ(world.CraneIndex("crawler"), -1);
  EXPECT_EQ(world.axis_limits(1, crane::kSlew).max, 111.0);  // scenario, not the message
  EXPECT_EQ(world.axis_limits(0, crane::kHoist).max_speed, 0.5 + 0.3);

  const crane_msgs::lcmt_crane_state tail = testing::CraneState(1, "tail");
  const crane::JointState j = world.joints(1);
  EXPECT_EQ(j.position[crane::kTravel], tail.travel_m);
  EXPECT_EQ(j.position[crane::kSlew], tail.slew_rad);
  EXPECT_EQ(j.position[crane::kLuff], tail.luff_rad);
  EXPECT_EQ(j.position[crane::kHoist], tail.rope_length_m);
  EXPECT_EQ(j.velocity[crane::kTravel], tail.travel_rate_m_s);
  EXPECT_EQ(j.velocity[crane::kSlew], tail.slew_rate_rad_s);
  EXPECT_EQ(j.velocity[crane::kLuff], tail.luff_rate_rad_s);
  EXPECT_EQ(j.velocity[crane::kHoist], tail.rope_rate_m_s);
  EXPECT_EQ(world.heading_rad(1), tail.heading_rad);
  EXPECT_EQ(world.hook_world_m(1), Eigen::Vector3d(tail.hook_world_m[0], tail.hook_world_m[1], tail.hook_world_m[2]));
  EXPECT_EQ(world.boom_tip_world_m(0), Eigen::Vector3d(testing::CraneState(0, "main").boom_tip_world_m[0],
                                                       testing::CraneState(0, "main").boom_tip_world_m[1],
                                                       testing::CraneState(0, "main").boom_tip_world_m[2]));
  EXPECT_EQ(world.load_tilt_rad(), 0.7);
  EXPECT_EQ(world.load_clearance_m(), 1.25);
  EXPECT_EQ(world.load_speed_m_s(), 0.12);
  EXPECT_EQ(world.load_supported_fraction(), 0.35);
}

TEST(ConsolePlanWorldTest, OwnCraneCommandsMapToTheirFieldsAndPartnerCommandsAreIgnored) {
  const physics::Scenario scenario = TwoCraneScenario();
  ConsolePlanWorld world(scenario, 1);  // the tail console
  crane::OperatorCommand own;
  own.boom_up = 0.6;
  own.hoist_up = -0.25;
  own.slew_left = 0.1;
  own.travel_forward = -0.9;
  world.SetCommand(1, own);
  crane::OperatorCommand partner;
  partner.boom_up = -1.0;
  partner.hoist_up = 1.0;
  world.SetCommand(0, partner);

  crane_msgs::lcmt_operator_command m{};
  m.dead_man = 1;
  world.FillAxes(&m);
  EXPECT_FLOAT_EQ(m.boom_up, 0.6f);
  EXPECT_FLOAT_EQ(m.hoist_up, -0.25f);
  EXPECT_FLOAT_EQ(m.slew_left, 0.1f);
  EXPECT_FLOAT_EQ(m.travel_forward, -0.9f);
  EXPECT_EQ(m.dead_man, 1);  // other fields left alone

  EXPECT_TRUE(world.Tie(0));  // the partner's tie: true, but nothing to send
  EXPECT_FALSE(world.TakeTieRequest());
  world.Release(0);
  EXPECT_FALSE(world.TakeReleaseRequest());
  EXPECT_TRUE(world.Tie(1));
  EXPECT_TRUE(world.TakeTieRequest());
  EXPECT_FALSE(world.TakeTieRequest());  // once per request
  world.Release(1);
  EXPECT_TRUE(world.TakeReleaseRequest());
  EXPECT_FALSE(world.TakeReleaseRequest());
}

TEST(ConsolePlanWorldTest, SticksAreSanitisedIntoTheMessage) {
  const physics::Scenario scenario = TwoCraneScenario();
  ConsolePlanWorld world(scenario, 0);
  crane::OperatorCommand c;
  c.boom_up = std::nan("");
  c.hoist_up = 4.0;
  world.SetCommand(0, c);
  crane_msgs::lcmt_operator_command m{};
  world.FillAxes(&m);
  EXPECT_EQ(m.boom_up, 0.0f);
  EXPECT_EQ(m.hoist_up, 1.0f);
}

TEST(ConsolePlanWorldTest, RejectsACraneTheScenarioLacks) {
  const physics::Scenario scenario = TwoCraneScenario();
  EXPECT_THROW(ConsolePlanWorld(scenario, 2), std::invalid_argument);
}

// The main console runs a plan in which both cranes goto a target, then waits for `reached`
// on all cranes. The test integrates the main crane from the console's sticks and moves the
// tail itself at t = 8 s; the plan must wait for the tail and then end.
TEST(ConsolePlanWorldTest, PlanWaitsForThePartnerFromTheSharedWorldState) {
  const physics::Scenario scenario = TwoCraneScenario();
  physics::Plan plan;
  plan.name = "two-cranes";
  physics::PlanStep main_goto;
  main_goto.line = 1;
  main_goto.crane = "main";
  main_goto.action = physics::PlanAction::kGoto;
  main_goto.axis = crane::kHoist;
  main_goto.target = 19.0;  // from 21 m: hoist up 2 m
  physics::PlanStep tail_goto = main_goto;
  tail_goto.line = 2;
  tail_goto.crane = "tail";
  tail_goto.axis = crane::kTravel;
  tail_goto.target = 4.0;  // from 3 m
  physics::PlanStep wait;
  wait.line = 3;
  wait.condition = physics::PlanCondition::kReached;
  wait.timeout_s = 60.0;
  physics::PlanStep end;
  end.line = 4;
  end.action = physics::PlanAction::kEnd;
  plan.steps = {main_goto, tail_goto, wait, end};

  ConsolePlanWorld world(scenario, 0);
  auto state = WorldState(0.0);
  for (auto& c : state.cranes) {  // at rest
    c.travel_rate_m_s = c.slew_rate_rad_s = c.luff_rate_rad_s = c.rope_rate_m_s = 0.0;
  }
  world.SetWorldState(state);
  physics::PlanRunner runner(plan, world);
  const double dt = 1.0 / 60;  // one world state per physics frame
  const double vmax = scenario.cranes[0].crane.axes[crane::kHoist].max_speed;
  double ended_at = -1.0;
  double main_reached_at = -1.0;
  for (int frame = 0; frame < 60 * 30; ++frame) {
    const double t = frame * dt;
    state.utime = static_cast<int64_t>(std::llround(t * 1e6));
    world.SetWorldState(state);
    if (!runner.Update(&world)) {
      ended_at = t;
      break;
    }
    // Main: rope rate from the console's stick (hoist_up + = rope shortens).
    auto& main = state.cranes[0];
    main.rope_rate_m_s = -world.own_command().hoist_up * vmax;
    main.rope_length_m += main.rope_rate_m_s * dt;
    if (main_reached_at < 0.0 && std::abs(main.rope_length_m - 19.0) < 2e-3) main_reached_at = t;
    // Tail: its own console gets it there at 20 s (the main crane's goto needs about 14 s).
    if (t >= 20.0) state.cranes[1].travel_m = 4.0;
  }
  ASSERT_FALSE(runner.failed()) << runner.failure();
  ASSERT_GT(ended_at, 0.0) << "plan did not end";
  ASSERT_GT(main_reached_at, 0.0);
  EXPECT_LT(main_reached_at, 20.0);  // the main crane was there first...
  EXPECT_GE(ended_at, 20.0);         // ...and the plan still waited for the tail
  EXPECT_LT(ended_at, 20.0 + 3 * dt);
  EXPECT_NEAR(state.cranes[0].rope_length_m, 19.0, 2e-3);
}

}  // namespace
}  // namespace rig::console
