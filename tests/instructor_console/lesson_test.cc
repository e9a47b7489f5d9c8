// The instructor's actions as physics-proc receives them, and lesson files: what a step means and
// how a bad one is reported (file:line, key, rule).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "config/yaml_reader.h"
#include "instructor/actions.h"
#include "instructor/lesson.h"

namespace rig::instructor {
namespace {

Action Parsed(const std::vector<std::string>& words) {
  Action a;
  const std::string why = ParseAction(words, &a);
  EXPECT_EQ(why, "") << words[0];
  return a;
}

std::string Why(const std::vector<std::string>& words) {
  Action a;
  return ParseAction(words, &a);
}

TEST(ActionTest, FaultValuesInSiUnitsWithTheirDefaults) {
  const Action wind = Parsed({"fault", "wind", "--speed", "12", "--direction", "270", "--gust", "6", "--gust-length",
                              "4", "--period", "20", "--duration", "60"});
  EXPECT_EQ(wind.code, 7);
  EXPECT_EQ(wind.argument, 1);
  EXPECT_DOUBLE_EQ(wind.values[0], 12.0);
  EXPECT_NEAR(wind.values[1], 1.5 * M_PI, 1e-12);  // degrees in, radians out
  EXPECT_DOUBLE_EQ(wind.timing_s[1], 60.0);
  EXPECT_DOUBLE_EQ(wind.timing_s[2], 20.0);
  const Action slip = Parsed({"fault", "slip", "--crane", "tail"});
  EXPECT_EQ(slip.crane_index, 1);
  EXPECT_DOUBLE_EQ(slip.values[0], 0.05);
  const Action stuck = Parsed({"fault", "stuck", "--crane", "main", "--stick", "hoist", "--value", "-0.5"});
  EXPECT_EQ(stuck.argument, 7);
  EXPECT_DOUBLE_EQ(stuck.values[0], 3.0);
  EXPECT_DOUBLE_EQ(stuck.values[1], -0.5);
  const Action frozen = Parsed({"fault", "lmi", "--crane", "main"});
  EXPECT_DOUBLE_EQ(frozen.values[0], 0.0);
  const Action scaled = Parsed({"fault", "lmi", "--crane", "main", "--factor", "0.5"});
  EXPECT_DOUBLE_EQ(scaled.values[0], 1.0);
  EXPECT_DOUBLE_EQ(scaled.values[1], 0.5);
  EXPECT_EQ(Parsed({"backtrack", "last"}).argument, -1);
  EXPECT_EQ(Parsed({"backtrack", "3"}).argument, 3);
  EXPECT_EQ(Parsed({"snapshot", "--label", "before the slew"}).text, "before the slew");
  EXPECT_TRUE(Parsed({"snapshot"}).reported());
  EXPECT_FALSE(Parsed({"pause"}).reported());
}

TEST(ActionTest, BadWordsNameTheOptionAndTheRule) {
  EXPECT_EQ(Why({"fault", "slip"}), "fault slip needs --crane main|tail");
  EXPECT_EQ(Why({"fault", "wind", "--speed", "70"}), "--speed '70': expected a number in [0, 60]");
  EXPECT_EQ(Why({"fault", "latency", "--crane", "tail"}), "fault latency needs --latency");
  EXPECT_EQ(Why({"fault", "stuck", "--crane", "tail", "--value", "1"}), "fault stuck needs --stick travel|slew|luff|hoist");
  EXPECT_EQ(Why({"fault", "hail"}), "fault: expected wind, slip, slew-brake, stall, settle, lmi, link, latency or stuck");
  EXPECT_EQ(Why({"fault", "slew-brake", "--crane", "main", "--resistance", "10"}),
            "--resistance '10': expected a number in [1000, 1e+12]");
  EXPECT_EQ(Parsed({"fault", "stall", "--crane", "tail"}).argument, 8);
  EXPECT_DOUBLE_EQ(Parsed({"fault", "slew-brake", "--crane", "tail"}).values[0], 1e8);
  EXPECT_EQ(Why({"backtrack", "0"}), "backtrack: expected a snapshot number, 'last' or 'start' (the session's start)");
  EXPECT_EQ(Why({"backtrack", "2.5"}), "backtrack: expected a snapshot number, 'last' or 'start' (the session's start)");
  EXPECT_EQ(Why({"pause", "--speed", "3"}), "--speed applies to faults only");
  EXPECT_EQ(Why({"fault", "slip", "--crane", "main", "--tilt", "2"}), "--tilt does not apply to fault slip");
  EXPECT_EQ(Why({"estop", "--crane", "boom"}), "--crane 'boom': expected main, tail or all");
  EXPECT_EQ(Why({"snapshot", "--label", std::string(49, 'x')}), "--label: at most 48 characters");
  EXPECT_EQ(Why({"fly"}), "unknown action 'fly'");
  EXPECT_EQ(Why({"fault", "wind", "--in"}), "--in needs a value");
}

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(LessonTest, StepsWithTheirMomentsAndActions) {
  const std::string path = Write("good.yaml",
                                 "lesson:\n"
                                 "  name: gusts during the tailing\n"
                                 "  step_timeout_s: 60\n"
                                 "  steps:\n"
                                 "    - {at_s: 5, do: snapshot, label: before the gust}\n"
                                 "    - {when_tilt_deg: 20, do: \"fault wind --speed 8 --gust 6 --gust-length 4\"}\n"
                                 "    - {after_s: 10, do: \"fault link --crane tail --duration 2\"}\n"
                                 "    - {do: \"backtrack last\"}\n");
  const Lesson lesson = LoadLesson(path);
  EXPECT_EQ(lesson.name, "gusts during the tailing");
  EXPECT_DOUBLE_EQ(lesson.step_timeout_s, 60.0);
  ASSERT_EQ(lesson.steps.size(), 4u);
  EXPECT_DOUBLE_EQ(lesson.steps[0].at_s, 5.0);
  EXPECT_EQ(lesson.steps[0].action.text, "before the gust");
  EXPECT_DOUBLE_EQ(lesson.steps[1].when_tilt_deg, 20.0);
  EXPECT_EQ(lesson.steps[1].action.argument, 1);
  EXPECT_DOUBLE_EQ(lesson.steps[2].after_s, 10.0);
  EXPECT_EQ(lesson.steps[2].action.crane_index, 1);
  EXPECT_EQ(lesson.steps[3].action.argument, -1);
  EXPECT_LT(lesson.steps[3].at_s + lesson.steps[3].when_tilt_deg + lesson.steps[3].after_s, 0.0);  // at once
  EXPECT_EQ(lesson.steps[2].line, 7);
}

void ExpectError(const std::string& body, const std::string& expected) {
  const std::string path = Write("bad.yaml", body);
  try {
    LoadLesson(path);
    ADD_FAILURE() << "no error for: " << body;
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path + ":"), std::string::npos) << e.what();
  }
}

TEST(LessonTest, ABadStepIsNamedByFileLineKeyAndRule) {
  ExpectError("lesson:\n  name: x\n  steps:\n    - {at_s: 1, do: \"fault slip\"}\n",
              ":4: key 'lesson.steps[0].do': fault slip needs --crane main|tail");
  ExpectError("lesson:\n  name: x\n  steps:\n    - {at_s: 1, when_tilt_deg: 3, do: pause}\n",
              "a step has one moment");
  ExpectError("lesson:\n  name: x\n  steps:\n    - {at: 1, do: pause}\n", "key 'lesson.steps[0].at'");
  ExpectError("lesson:\n  name: x\n  steps:\n    - {when_tilt_deg: 95, do: pause}\n", "[0, 90]");
  ExpectError("lesson:\n  name: x\n  steps: []\n", "steps");
}

}  // namespace
}  // namespace rig::instructor
