// The tandem rule enforced by the LMI (scenario safety.tandem_block): while both cranes carry the
// vessel, a crane whose tandem_factor x hook load exceeds its chart is blocked like one at 100 %
// of its chart, although its own load is below the chart. The tail crane's chart is cut to 70 t
// everywhere: lifted, it carries about 63 t (below the chart, 90 %) but 1.2 x 63 t = 76 t is
// above it. With the rule enforced its hoist stops; without, it goes on hoisting.
#include <gtest/gtest.h>

#include "config/rig_config.h"
#include "physics/simulation.h"

namespace rig::physics {
namespace {

const std::string kScenario = std::string(RIG_SOURCE_DIR) + "/configs/tailing_lift.yaml";

struct LiftRun {
  double tail_rope_change_m = 0.0;
  bool tandem_blocking = false;
  uint32_t blocked_mask = 0;
  double tail_pct = 0.0;
};

LiftRun LiftWithWeakTailChart(bool enforce) {
  Scenario s = config::LoadScenario(kScenario);
  for (auto& point : s.cranes[1].crane.load_chart) point.capacity_kg = 70000.0;
  s.safety.tandem_block = enforce;
  Simulation sim(s);
  EXPECT_TRUE(sim.Tie(0));
  EXPECT_TRUE(sim.Tie(1));
  const double rope0 = sim.control(1).joints.position[crane::kHoist];
  for (int c = 0; c < 2; ++c) sim.SetCommand(c, crane::OperatorCommand{0, 0, 0, 1.0});
  LiftRun run;
  for (int i = 0; i < 12000; ++i) {
    EXPECT_TRUE(sim.Step());
    run.tandem_blocking = run.tandem_blocking || sim.readings(1).lmi.tandem_blocking;
  }
  run.tail_rope_change_m = sim.control(1).joints.position[crane::kHoist] - rope0;
  run.blocked_mask = sim.readings(1).lmi.blocked_mask;
  run.tail_pct = sim.readings(1).lmi.capacity_pct;
  return run;
}

TEST(TandemBlockTest, BrokenTandemRuleBlocksHoistingWhenEnforced) {
  const LiftRun enforced = LiftWithWeakTailChart(true);
  const LiftRun unenforced = LiftWithWeakTailChart(false);
  EXPECT_TRUE(enforced.tandem_blocking) << "the tandem rule never blocked the tail";
  EXPECT_FALSE(unenforced.tandem_blocking);
  EXPECT_LT(enforced.tail_pct, 100.0) << "the tail's own load stayed below its chart";
  EXPECT_GT(enforced.tail_pct * 1.2, 100.0) << "but 1.2 x its load is above it";
  EXPECT_NE(enforced.blocked_mask & crane::BlockBit(crane::kHoist, -1), 0u) << "hoist up is blocked";
  // Hoisting shortens the rope: without the rule the tail hoists on, with it it stops early.
  EXPECT_LT(unenforced.tail_rope_change_m, enforced.tail_rope_change_m - 0.2)
      << "enforced " << enforced.tail_rope_change_m << " m, free " << unenforced.tail_rope_change_m << " m";
}

}  // namespace
}  // namespace rig::physics
