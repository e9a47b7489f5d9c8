// Config files: the shipped ones load; bad ones fail with the file, the key and the allowed range.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "config/rig_config.h"
#include "config_test_files.h"

namespace rig::config {
namespace {

using test::kConfigs;
using test::PlanError;
using test::Replace;
using test::ScenarioError;
using test::ShippedScenario;
using test::TempFile;
using ::testing::HasSubstr;

TEST(ConfigTest, ShippedScenarioAndPlanLoad) {
  const physics::Scenario s = LoadScenario(kConfigs + "/tailing_lift.yaml");
  ASSERT_EQ(s.cranes.size(), 2u);
  EXPECT_EQ(s.cranes[0].crane.name, "main");
  EXPECT_EQ(s.steel.size(), 2682u);
  EXPECT_NEAR(s.load.mass_kg, 120000.0, 1e-9);
  for (const auto& c : s.cranes) {
    for (double q : c.initial_joints) EXPECT_TRUE(std::isfinite(q)) << c.crane.name;
  }
  const physics::Plan p = LoadPlan(kConfigs + "/plans/tailing_lift.yaml", s);
  EXPECT_GT(p.steps.size(), 10u);
  EXPECT_FALSE(LoadPlan(kConfigs + "/plans/tailing_lift_resume_main.yaml", s).steps.empty());
}

TEST(ConfigTest, EveryShippedSceneLoadsWithItsElementCount) {
  for (int n : {840, 1937, 2682, 26820}) {
    const auto params = LoadSteelFrame(kConfigs + "/scenes/frame_" + std::to_string(n) + ".yaml");
    EXPECT_EQ(params.element_count, n);
  }
}

TEST(ConfigTest, UnknownKeyNamesFileLineAndKey) {
  const std::string base = ShippedScenario();
  const std::string e = ScenarioError(Replace(base, "    mass_kg: 120000.0", "    mass_kg: 120000.0\n    colour: red"));
  EXPECT_THAT(e, HasSubstr("bad_scenario_test.yaml:"));
  EXPECT_THAT(e, HasSubstr("key 'scenario.load.colour': unknown key"));
}

TEST(ConfigTest, OutOfRangeValueNamesTheAllowedRange) {
  const std::string base = ShippedScenario();
  const std::string e = ScenarioError(Replace(base, "max_speed_m_s: 0.15", "max_speed_m_s: -3"));
  EXPECT_THAT(e, HasSubstr("bad_scenario_test.yaml:"));
  EXPECT_THAT(e, HasSubstr("key 'scenario.cranes[0].axes.hoist.max_speed_m_s': value -3 is outside the allowed range"));
}

TEST(ConfigTest, MissingRequiredKeyIsNamed) {
  const std::string base = ShippedScenario();
  const std::string e = ScenarioError(Replace(base, "    diameter_m: 4.5\n", ""));
  EXPECT_THAT(e, HasSubstr("key 'scenario.load.diameter_m': required key is missing"));
}

TEST(ConfigTest, BadLoadChartIsNamed) {
  const std::string base = ShippedScenario();
  const std::string e = ScenarioError(Replace(base, "[[8, 400], [10, 350]", "[[8, 400], [7, 350]"));
  EXPECT_THAT(e, HasSubstr("key 'scenario.cranes[0].load_chart_t': entry 1: radii must increase strictly"));
}

TEST(ConfigTest, MissingFileAndSyntaxErrorNameTheFile) {
  try {
    LoadScenario(kConfigs + "/no_such_file.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("no_such_file.yaml: cannot open the file"));
  }
  const std::string e = ScenarioError("scenario: [unclosed\n");
  EXPECT_THAT(e, HasSubstr("bad_scenario_test.yaml:"));
  EXPECT_THAT(e, HasSubstr("YAML syntax error"));
}

TEST(ConfigTest, SceneElementCountBeyondTheGridIsRejected) {
  TempFile f("bad_scene_test.yaml", "steel_frame:\n  bays_x: 2\n  bays_y: 2\n  storeys: 1\n  element_count: 5000\n");
  try {
    LoadSteelFrame(f.path());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("key 'steel_frame.element_count': value 5000 is outside the allowed range [0, 21]"));
  }
}

TEST(ConfigTest, BadPlanStepsAreNamed) {
  EXPECT_THAT(PlanError("plan:\n  steps:\n    - {crane: boss, action: tie}\n"),
              HasSubstr("bad_plan_test.yaml:3: key 'plan.steps[0].crane': unknown crane 'boss'"));
  EXPECT_THAT(PlanError("plan:\n  steps:\n    - {crane: main, action: jump}\n"),
              HasSubstr("key 'plan.steps[0].action': unknown action 'jump'"));
  EXPECT_THAT(PlanError("plan:\n  steps:\n    - {crane: main, action: goto, axis: hoist, target_m: 500}\n"),
              HasSubstr("key 'plan.steps[0].target_m'"));
  EXPECT_THAT(PlanError("plan:\n  steps:\n    - {at_s: 5}\n    - {at_s: 2}\n"),
              HasSubstr("key 'plan.steps[1].at_s': steps must not go back in time"));
  EXPECT_THAT(PlanError("plan:\n  steps:\n    - {crane: main, action: drive, hoist_up: 3}\n"),
              HasSubstr("key 'plan.steps[0].hoist_up': value 3 is outside the allowed range [-1, 1]"));
  EXPECT_THAT(PlanError("plan:\n  steps:\n    - {when: sunrise}\n"), HasSubstr("unknown condition 'sunrise'"));
}

}  // namespace
}  // namespace rig::config
