// Strict configs: every rule that ties values together, duplicate keys, references to names and
// files, and the size of a scene. Each test checks the whole error: file:line, key path and the
// rule broken.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "config/rig_config.h"
#include "config_test_files.h"

namespace rig::config {
namespace {

using test::kConfigs;
using test::LineOf;
using test::PlanError;
using test::Replace;
using test::ScenarioError;
using test::SceneError;
using test::ShippedScenario;
using ::testing::HasSubstr;

// "<file>:<line>: key '<key>': <message>" as the scenario, scene and plan errors start.
std::string At(const std::string& file, int line, const std::string& key, const std::string& message) {
  return file + ":" + std::to_string(line) + ": key '" + key + "': " + message;
}

const char kScenarioFile[] = "_bad_scenario_test.yaml";
const char kSceneFile[] = "_bad_scene_test.yaml";
const char kPlanFile[] = "_bad_plan_test.yaml";

// --- Duplicate keys (yaml-cpp keeps both and answers with the first) ---------------------------

TEST(ConfigRulesTest, DuplicateKeyInTheLoadNamesBothLines) {
  const std::string text =
      Replace(ShippedScenario(), "    mass_kg: 120000.0\n", "    mass_kg: 120000.0\n    mass_kg: 1.0\n");
  const int first = LineOf(text, "    mass_kg: 120000.0"), second = LineOf(text, "    mass_kg: 1.0");
  EXPECT_THAT(ScenarioError(text),
              HasSubstr(At(kScenarioFile, second, "scenario.load.mass_kg",
                           "duplicate key: given at line " + std::to_string(first) + " column 5 and again at line " +
                               std::to_string(second) + " column 5; a key may appear only once in a map")));
}

TEST(ConfigRulesTest, RepeatedScenarioBlockIsRefused) {
  const std::string text = ShippedScenario() + "scenario:\n  name: second\n";
  const int first = LineOf(text, "scenario:\n"), second = LineOf(text, "scenario:\n  name: second");
  EXPECT_THAT(ScenarioError(text),
              HasSubstr(At(kScenarioFile, second, "scenario",
                           "duplicate key: given at line " + std::to_string(first) + " column 1 and again at line " +
                               std::to_string(second) + " column 1; a key may appear only once in a map")));
}

TEST(ConfigRulesTest, DuplicateKeyInAPlanStepFlowMapIsRefused) {
  EXPECT_THAT(PlanError("plan:\n  steps:\n    - {crane: main, action: tie, action: release}\n"),
              HasSubstr(At(kPlanFile, 3, "plan.steps[0].action",
                           "duplicate key: given at line 3 column 21 and again at line 3 column 34; "
                           "a key may appear only once in a map")));
}

TEST(ConfigRulesTest, DuplicateKeyInASceneIsRefused) {
  EXPECT_THAT(SceneError("steel_frame:\n  bays_x: 2\n  bays_y: 2\n  bays_x: 3\n  storeys: 1\n"),
              HasSubstr(At(kSceneFile, 4, "steel_frame.bays_x",
                           "duplicate key: given at line 2 column 3 and again at line 4 column 3; "
                           "a key may appear only once in a map")));
}

// --- Load charts ---------------------------------------------------------------------------------

// --- The step against the elastic rope ----------------------------------------------------------

TEST(ConfigRulesTest, StepTooLongForTheHookBounceIsRefusedWithTheFigures) {
  // The main crane's 5 t hook on 2 m of 10 falls of EA 5e7 N: k = 2.5e8 N/m, period 28.1 ms.
  for (const char* dt : {"0.005", "0.02"}) {
    const std::string text = Replace(ShippedScenario(), "    dt_s: 0.001\n", std::string("    dt_s: ") + dt + "\n");
    EXPECT_THAT(ScenarioError(text),
                HasSubstr(At(kScenarioFile, LineOf(text, "    dt_s:"), "scenario.sim.dt_s",
                             "step " + std::to_string(static_cast<int>(std::stod(dt) * 1000)) +
                                 " ms is too long for crane 'main': its hook block (5 t) on the shortest line its "
                                 "hoist allows (2 m of 10 falls, EA 5e+07 N) bounces with a period of 28.1")));
    EXPECT_THAT(ScenarioError(text), HasSubstr("the step must be at most 1/20 of it, 1.4"));
  }
  // 1 ms resolves both cranes' (the tail's 3 t hook allows up to 1.09 ms). The rigid rope has no
  // such bounce.
  EXPECT_EQ(ScenarioError(ShippedScenario()), "no error");
  EXPECT_EQ(ScenarioError(Replace(ShippedScenario(), "    dt_s: 0.001\n", "    dt_s: 0.005\n    rope_model: rigid\n")),
            "no error");
}

TEST(ConfigRulesTest, LoadChartCapacityRisingWithRadiusIsRefused) {
  const std::string text = Replace(ShippedScenario(), "[10, 350], [12, 300]", "[10, 350], [12, 360]");
  EXPECT_THAT(ScenarioError(text),
              HasSubstr(At(kScenarioFile, LineOf(text, "load_chart_t: [[8, 400]"), "scenario.cranes[0].load_chart_t",
                           "entry 2: capacity 360 t at 12 m is above 350 t at 10 m; "
                           "capacity must not increase as the radius increases")));
}

TEST(ConfigRulesTest, LoadChartRadiiMustIncreaseStrictly) {
  const std::string text = Replace(ShippedScenario(), "[[6, 200], [8, 160]", "[[6, 200], [6, 160]");
  EXPECT_THAT(ScenarioError(text),
              HasSubstr(At(kScenarioFile, LineOf(text, "load_chart_t: [[6, 200]"), "scenario.cranes[1].load_chart_t",
                           "entry 1: radii must increase strictly (6 m after 6 m)")));
}

// --- Names: cranes, lugs and the rigging's references to lugs -----------------------------------

TEST(ConfigRulesTest, LugListedTwiceForOneCraneIsRefused) {
  const std::string text = Replace(ShippedScenario(), "lugs: [top-left, top-right]", "lugs: [top-left, top-left]");
  EXPECT_THAT(ScenarioError(text),
              HasSubstr(At(kScenarioFile, LineOf(text, "lugs: [top-left, top-left]"), "scenario.cranes[0].rigging.lugs",
                           "lug 'top-left' is listed twice; a crane's slings tie to different lugs")));
}

TEST(ConfigRulesTest, UnknownRiggingLugNamesFileLineAndKey) {
  const std::string text = Replace(ShippedScenario(), "lugs: [tail]", "lugs: [nowhere]");
  EXPECT_THAT(ScenarioError(text),
              HasSubstr(At(kScenarioFile, LineOf(text, "lugs: [nowhere]"), "scenario.cranes[1].rigging.lugs",
                           "unknown lug 'nowhere'; each must be one of the load's lugs "
                           "(scenario.load.lugs: top-left, top-right, tail)")));
}

TEST(ConfigRulesTest, TwoCranesWithTheSameNameAreRefused) {
  const std::string text = Replace(ShippedScenario(), "    - name: tail", "    - name: main");
  const int first = LineOf(text, "    - name: main"),
            second = LineOf(text, "    - name: main\n      geometry: {x0_m: -26.0");
  EXPECT_THAT(ScenarioError(text),
              HasSubstr(At(kScenarioFile, second, "scenario.cranes[1].name",
                           "crane name 'main' is already used by scenario.cranes[0].name at line " +
                               std::to_string(first) + "; crane names must be unique")));
}

TEST(ConfigRulesTest, CraneNameLongerThan32CharactersIsRefused) {
  const std::string text = Replace(ShippedScenario(), "    - name: main\n", "    - name: " + std::string(33, 'm') + "\n");
  EXPECT_THAT(ScenarioError(text), HasSubstr("key 'scenario.cranes[0].name': at most 32 characters"));
}

TEST(ConfigRulesTest, EmptyCraneNameIsRefused) {
  const std::string text = Replace(ShippedScenario(), "    - name: tail", "    - name: \"\"");
  EXPECT_THAT(ScenarioError(text),
              HasSubstr(At(kScenarioFile, LineOf(text, "    - name: \"\""), "scenario.cranes[1].name",
                           "the name is empty; every crane needs a non-empty name")));
}

TEST(ConfigRulesTest, DuplicateLugNamesOnTheLoadAreRefused) {
  const std::string text = Replace(ShippedScenario(), "{name: top-right,", "{name: top-left,");
  const int first = LineOf(text, "{name: top-left,"), second = LineOf(text, "position_m: [0.0, 2.55, 13.5]");
  EXPECT_THAT(ScenarioError(text),
              HasSubstr(At(kScenarioFile, second, "scenario.load.lugs[1].name",
                           "lug name 'top-left' is already used by scenario.load.lugs[0].name at line " +
                               std::to_string(first) + "; lug names must be unique")));
}

// --- Geometry of the load --------------------------------------------------------------------------

TEST(ConfigRulesTest, LugFarOffTheShellIsRefused) {
  const std::string text = Replace(ShippedScenario(), "[-3.25, 0.0, -14.0]", "[-20.0, 0.0, -14.0]");
  EXPECT_THAT(ScenarioError(text),
              HasSubstr(At(kScenarioFile, LineOf(text, "[-20.0, 0.0, -14.0]"), "scenario.load.lugs[2].position_m",
                           "lug 'tail' is 17.75 m outside the load's surface (cylinder 4.5 m diameter, 30 m long, "
                           "load frame z along its axis); a lug must lie within 1.5 m of the surface")));
}

TEST(ConfigRulesTest, LugBeyondTheEndOrDeepInsideIsRefused) {
  const std::string beyond = Replace(ShippedScenario(), "[0.0, 2.55, 13.5]", "[0.0, 0.0, 17.5]");
  EXPECT_THAT(ScenarioError(beyond),
              HasSubstr(At(kScenarioFile, LineOf(beyond, "[0.0, 0.0, 17.5]"), "scenario.load.lugs[1].position_m",
                           "lug 'top-right' is 2.5 m outside the load's surface")));
  const std::string inside = Replace(ShippedScenario(), "[0.0, 2.55, 13.5]", "[0.0, 0.0, 0.0]");
  EXPECT_THAT(ScenarioError(inside), HasSubstr("key 'scenario.load.lugs[1].position_m': lug 'top-right' is 2.25 m "
                                               "inside the load's surface"));
}

TEST(ConfigRulesTest, CentreOfMassOutsideTheVesselIsRefused) {
  const std::string text = Replace(ShippedScenario(), "cog_m: [0.0, 0.0, 0.0]", "cog_m: [100.0, 0.0, 0.0]");
  EXPECT_THAT(ScenarioError(text),
              HasSubstr(At(kScenarioFile, LineOf(text, "cog_m: [100.0"), "scenario.load.cog_m",
                           "the centre of mass [100, 0, 0] is 97.75 m outside the load (cylinder 4.5 m diameter, "
                           "30 m long, load frame z along its axis); it must lie inside the cylinder")));
}

// --- Initial joints --------------------------------------------------------------------------------

const char kMainInitial[] = "initial: {travel_m: 0.0, slew_deg: auto, boom_angle_deg: auto, rope_length_m: auto}";

TEST(ConfigRulesTest, GivenInitialJointOutsideTheAxisLimitsIsRefused) {
  const std::string text = Replace(ShippedScenario(), kMainInitial,
                                   "initial: {travel_m: 0.0, slew_deg: auto, boom_angle_deg: 20, rope_length_m: 30}");
  EXPECT_THAT(
      ScenarioError(text),
      HasSubstr(At(kScenarioFile, LineOf(text, "boom_angle_deg: 20"), "scenario.cranes[0].initial.boom_angle_deg",
                   "value 20 deg is outside the axis limits [30, 85] deg of crane 'main' (axes.luff); "
                   "initial joints must lie within the axis limits")));
  const std::string travel = Replace(ShippedScenario(), "initial: {travel_m: 0.0", "initial: {travel_m: 9.0");
  EXPECT_THAT(ScenarioError(travel),
              HasSubstr(At(kScenarioFile, LineOf(travel, "travel_m: 9.0"), "scenario.cranes[0].initial.travel_m",
                           "value 9 m is outside the axis limits [-5, 5] m of crane 'main' (axes.travel)")));
}

TEST(ConfigRulesTest, AutoInitialJointResolvedOutsideTheAxisLimitsIsRefused) {
  // The main boom over its lugs (16 m radius) stands at about 76 deg; allow only 80..85 deg.
  const std::string text =
      Replace(ShippedScenario(), "luff: {min_boom_angle_deg: 30.0", "luff: {min_boom_angle_deg: 80.0");
  const std::string e = ScenarioError(text);
  EXPECT_THAT(e, HasSubstr(std::string(kScenarioFile) + ":" + std::to_string(LineOf(text, kMainInitial)) +
                           ": key 'scenario.cranes[0].initial.boom_angle_deg': 'auto' resolves to 76."));
  EXPECT_THAT(e, HasSubstr(" deg, outside the axis limits [80, 85] deg of crane 'main' (axes.luff); "
                           "initial joints must lie within the axis limits"));
}

TEST(ConfigRulesTest, AutoInitialJointsThatCannotBeResolvedNameTheCrane) {
  const std::string text = Replace(ShippedScenario(), "boom_length_m: 60.0", "boom_length_m: 10.0");
  EXPECT_THAT(ScenarioError(text), HasSubstr(At(kScenarioFile, LineOf(text, kMainInitial), "scenario.cranes[0].initial",
                                                "crane 'main': boom cannot reach radius")));
}

// --- Files ---------------------------------------------------------------------------------------

TEST(ConfigRulesTest, SceneThatIsADirectoryNamesTheScenarioLineAndKey) {
  const std::string text =
      Replace(ShippedScenario(), "scene: " + kConfigs + "/scenes/frame_2682.yaml", "scene: " + kConfigs + "/scenes");
  EXPECT_THAT(ScenarioError(text),
              HasSubstr(At(kScenarioFile, 8, "scenario.scene",
                           "scene file '" + kConfigs + "/scenes' is not a readable file (it is a directory)")));
  const std::string missing = Replace(ShippedScenario(), "frame_2682.yaml", "frame_0.yaml");
  EXPECT_THAT(
      ScenarioError(missing),
      HasSubstr(At(kScenarioFile, 8, "scenario.scene",
                   "scene file '" + kConfigs + "/scenes/frame_0.yaml' is not a readable file (it does not exist)")));
}

TEST(ConfigRulesTest, ConfigPathThatIsADirectoryIsRefused) {
  try {
    LoadScenario(kConfigs + "/scenes");
    FAIL() << "a directory loaded";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              kConfigs + "/scenes: cannot open the file: not a readable file (it is a directory)");
  }
}

// --- Scene size ----------------------------------------------------------------------------------

TEST(ConfigRulesTest, TenMillionMemberSceneIsRefusedBeforeGenerating) {
  EXPECT_THAT(
      SceneError("steel_frame:\n  bays_x: 1000\n  bays_y: 1000\n  storeys: 10\n  element_count: 10000000\n"),
      HasSubstr(At(kSceneFile, 5, "steel_frame.element_count",
                   "value 10000000 is above the limit of 200000 members per scene (allowed range [0, 200000])")));
  // The whole frame: (1001 * 1001 + 2 * 1000 * 1001) * 10 members.
  EXPECT_THAT(SceneError("steel_frame:\n  bays_x: 1000\n  bays_y: 1000\n  storeys: 10\n"),
              HasSubstr(At(kSceneFile, 2, "steel_frame.element_count",
                           "the whole frame (element_count 0 or absent) of the 1000 x 1000 bay, 10 storey grid "
                           "(bays_x, bays_y, storeys) has 30040010 members, above the limit of 200000 members per "
                           "scene; give element_count <= 200000 or a smaller grid")));
}

TEST(ConfigRulesTest, LargestShippedSceneIsWithinTheLimit) {
  EXPECT_EQ(LoadSteelFrame(kConfigs + "/scenes/frame_26820.yaml").element_count, 26820);
  EXPECT_EQ(SceneError("steel_frame:\n  bays_x: 1000\n  bays_y: 1000\n  storeys: 10\n  element_count: 200000\n"),
            "no error");
}

// --- Plans ---------------------------------------------------------------------------------------

TEST(ConfigRulesTest, PlanUnknownCraneNamesFileLineAndKey) {
  EXPECT_THAT(
      PlanError("plan:\n  steps:\n    - {at_s: 1.0, crane: main, action: tie}\n    - {crane: nowhere, action: tie}\n"),
      HasSubstr(At(kPlanFile, 4, "plan.steps[1].crane", "unknown crane 'nowhere'")));
}

// --- Clearance thresholds nest: alarm_m <= warning_m <= watch_m ----------------------------------

TEST(ConfigRulesTest, ClearanceWarningBeyondTheWatchDistanceIsRefused) {
  const std::string text = Replace(ShippedScenario(), "warning_m: 3.0", "warning_m: 30.0");
  EXPECT_THAT(ScenarioError(text), HasSubstr(At(kScenarioFile, LineOf(text, "  clearance: {"),
                                                "scenario.clearance.warning_m", "must not exceed watch_m")));
}

TEST(ConfigRulesTest, ClearanceAlarmBeyondTheWarningIsRefused) {
  const std::string text = Replace(ShippedScenario(), "alarm_m: 1.0", "alarm_m: 4.0");
  EXPECT_THAT(ScenarioError(text), HasSubstr(At(kScenarioFile, LineOf(text, "  clearance: {"),
                                                "scenario.clearance.alarm_m", "must not exceed warning_m")));
  EXPECT_THAT(ScenarioError(Replace(ShippedScenario(), "period_s: 0.01", "period_s: -1")),
              HasSubstr("key 'scenario.clearance.period_s': value -1 is outside the allowed range [0, 1]"));
}

}  // namespace
}  // namespace rig::config
