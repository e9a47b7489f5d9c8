// The load moment indicator acting on the simulated crane: an overloaded crane may lower and
// raise its boom, but neither hoist up nor boom down; below the warning band nothing is blocked.
#include <gtest/gtest.h>

#include "physics/simulation.h"
#include "test_scenarios.h"

namespace rig::physics {
namespace {

using testing::DampForStatics;
using testing::EmptySite;
using testing::StepFor;
using testing::TestCrane;

// One crane holding a 50 t load in the air; its chart is scaled so the hook load is `pct` %.
Scenario CraneHoldingLoad(double pct) {
  Scenario s = EmptySite();
  s.load.mass_kg = 50000.0;
  s.load.length_m = 6.0;
  s.load.diameter_m = 2.0;
  s.load.initial_position_m = Eigen::Vector3d(0.0, 0.0, 6.0);
  s.load.lugs = {{"top", Eigen::Vector3d(-1.0, 0.0, 0.0)}};  // on the shell above the centre
  CraneSetup c = TestCrane("main", 14.0, 0.0);
  c.rigging.lugs = {"top"};
  s.cranes.push_back(c);
  ResolveInitialJoints(&s);
  const double rope = s.cranes[0].initial_joints[crane::kHoist];
  const double gross_kg = 50000.0 + c.crane.hook_block_mass_kg + c.crane.rope_mass_kg_per_m * rope;
  s.cranes[0].crane.load_chart = {{2.0, gross_kg * 100.0 / pct}, {60.0, gross_kg * 100.0 / pct}};
  DampForStatics(&s);
  return s;
}

struct Moved {
  double rope_m, luff_rad, slew_rad, travel_m;
};

Moved Drive(double pct, const crane::OperatorCommand& cmd) {
  const Scenario s = CraneHoldingLoad(pct);
  Simulation sim(s);
  EXPECT_TRUE(sim.Tie(0));
  EXPECT_TRUE(StepFor(&sim, 4.0));  // the bounce after the tie dies, the LMI's 2 s window fills
  const auto before = sim.control(0).joints.position;
  for (int i = 0; i < 3000; ++i) {
    sim.SetCommand(0, cmd);
    EXPECT_TRUE(sim.Step()) << sim.stop_reason();
  }
  const auto after = sim.control(0).joints.position;
  return {after[crane::kHoist] - before[crane::kHoist], after[crane::kLuff] - before[crane::kLuff],
          after[crane::kSlew] - before[crane::kSlew], after[crane::kTravel] - before[crane::kTravel]};
}

crane::OperatorCommand Only(double crane::OperatorCommand::*field, double value) {
  crane::OperatorCommand c;
  c.*field = value;
  return c;
}

TEST(LmiSimTest, ReadsPercentOfChart) {
  const Scenario s = CraneHoldingLoad(95.0);
  Simulation sim(s);
  ASSERT_TRUE(sim.Tie(0));
  ASSERT_TRUE(StepFor(&sim, 4.0));
  EXPECT_NEAR(sim.readings(0).lmi.capacity_pct, 95.0, 0.1);
  EXPECT_EQ(sim.readings(0).lmi.state, crane::LmiState::kWarning);
}

TEST(LmiSimTest, OverloadBlocksHoistUpAndBoomDownButLetsLoweringThrough) {
  using C = crane::OperatorCommand;
  // {pct, command, axis moved, expected to move}
  struct Case {
    double pct;
    C cmd;
    const char* what;
    bool moves;
  };
  const Case cases[] = {
      {80.0, Only(&C::hoist_up, 1.0), "hoist up at 80 %", true},
      {95.0, Only(&C::hoist_up, 1.0), "hoist up at 95 % (warning only)", true},
      {105.0, Only(&C::hoist_up, 1.0), "hoist up at 105 %", false},
      {105.0, Only(&C::hoist_up, -1.0), "lower at 105 %", true},
      {105.0, Only(&C::boom_up, -1.0), "boom down at 105 %", false},
      {105.0, Only(&C::boom_up, 1.0), "boom up at 105 %", true},
      {80.0, Only(&C::boom_up, -1.0), "boom down at 80 %", true},
  };
  for (const Case& c : cases) {
    const Moved m = Drive(c.pct, c.cmd);
    const double moved = std::abs(c.cmd.hoist_up) > 0 ? std::abs(m.rope_m) : std::abs(m.luff_rad) * 30.0;
    if (c.moves) {
      EXPECT_GT(moved, 0.05) << c.what;
    } else {
      EXPECT_LT(moved, 1e-3) << c.what;
    }
  }
}

}  // namespace
}  // namespace rig::physics
