// Explosions are reported as explosions: a vessel started inside its saddles or buried in the
// ground is thrown out by the contact solver; the guard must stop the run as exploded (energy
// rising with no input, or a joint torn from its law), never let it go on as a lift.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "config/rig_config.h"
#include "physics/simulation.h"
#include "test_scenarios.h"

namespace rig::physics {
namespace {

Scenario Shipped() {
  return config::LoadScenario(std::string(RIG_SOURCE_DIR) + "/configs/tailing_lift.yaml");
}

// Ties both cranes and runs up to `seconds`; returns the stop reason ("" if it never stopped).
std::string RunTied(const Scenario& s, double seconds, double* stopped_at_s) {
  Simulation sim(s);
  for (int i = 0; i < sim.crane_count(); ++i) sim.Tie(i);
  std::string why;
  testing::StepFor(&sim, seconds, &why);
  *stopped_at_s = sim.time_s();
  return why;
}

struct Case {
  const char* name;
  double centre_z_m;  // the vessel's centre; 3.25 m rests it on its 1 m saddles
};

class ExplosionTest : public ::testing::TestWithParam<Case> {};

TEST_P(ExplosionTest, GuardStopsTheRunAsExplodedWithin1s) {
  Scenario s = Shipped();
  s.load.initial_position_m.z() = GetParam().centre_z_m;
  ResolveInitialJoints(&s);
  double t = 0.0;
  const std::string why = RunTied(s, 3.0, &t);
  std::printf("%s: stopped at %.3f s: %s\n", GetParam().name, t, why.c_str());
  EXPECT_NE(why.find("numerical guard"), std::string::npos) << GetParam().name << " ran on for 3 s";
  EXPECT_LE(t, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Starts, ExplosionTest,
                         ::testing::Values(Case{"into_saddles_1m", 3.25 - 1.0}, Case{"buried", 0.5}),
                         [](const auto& info) { return std::string(info.param.name); });

// The check can fail the other way: the same scenario resting on its saddles runs on.
TEST(ExplosionTest, ShippedStartRunsOnFor3s) {
  Scenario s = Shipped();
  double t = 0.0;
  EXPECT_EQ(RunTied(s, 3.0, &t), "");
}

}  // namespace
}  // namespace rig::physics
