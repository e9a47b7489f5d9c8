// Stick shaping (deadzone + expo) against its closed form, and the gamepad mapping file: the
// shipped file, and one error per rule with the text a person reads (file, key, why).
#include "console/input_mapping.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>

namespace rig::console {
namespace {

constexpr double kTolerance = 1e-12;

TEST(ShapeAxisTest, DeadzoneGivesZeroAndNoJumpAtItsEdge) {
  const AxisShaping s{0.2, 0.0};
  EXPECT_EQ(ShapeAxis(0.0, s), 0.0);
  EXPECT_EQ(ShapeAxis(0.19, s), 0.0);
  EXPECT_EQ(ShapeAxis(-0.2, s), 0.0);
  EXPECT_NEAR(ShapeAxis(0.2 + 1e-9, s), 0.0, 1e-8);  // continuous at the edge
  EXPECT_NEAR(ShapeAxis(0.6, s), 0.5, kTolerance);   // (0.6 - 0.2) / 0.8
  EXPECT_NEAR(ShapeAxis(1.0, s), 1.0, kTolerance);
  EXPECT_NEAR(ShapeAxis(-1.0, s), -1.0, kTolerance);
}

TEST(ShapeAxisTest, ExpoFollowsTheCubicBlend) {
  const AxisShaping s{0.1, 0.4};
  for (double raw : {0.15, 0.3, 0.55, 0.8, 0.99}) {
    const double m = (raw - 0.1) / 0.9;
    const double expected = 0.6 * m + 0.4 * m * m * m;
    EXPECT_NEAR(ShapeAxis(raw, s), expected, kTolerance) << raw;
    EXPECT_NEAR(ShapeAxis(-raw, s), -expected, kTolerance) << raw;  // odd
  }
  EXPECT_NEAR(ShapeAxis(1.0, {0.1, 1.0}), 1.0, kTolerance);     // full speed kept at full expo
  EXPECT_NEAR(ShapeAxis(0.55, {0.1, 1.0}), 0.125, kTolerance);  // pure cubic: 0.5^3
}

TEST(ShapeAxisTest, MonotonicAndBounded) {
  const AxisShaping s{0.12, 0.7};
  double previous = -2.0;
  for (int i = -1000; i <= 1000; ++i) {
    const double y = ShapeAxis(i / 1000.0, s);
    EXPECT_GE(y, previous) << i;
    EXPECT_LE(std::abs(y), 1.0);
    previous = y;
  }
}

TEST(ShapeAxisTest, NonFiniteIsNeutralAndOverRangeIsClamped) {
  const AxisShaping s{0.1, 0.3};
  EXPECT_EQ(ShapeAxis(std::numeric_limits<double>::quiet_NaN(), s), 0.0);
  EXPECT_EQ(ShapeAxis(std::numeric_limits<double>::infinity(), s), 0.0);
  EXPECT_NEAR(ShapeAxis(1.7, s), 1.0, kTolerance);
  EXPECT_NEAR(ShapeAxis(-32768.0 / 32767.0, s), -1.0, kTolerance);  // SDL's most negative
}

TEST(GamepadMappingTest, ShippedFileMatchesTheBuiltInDefault) {
  const std::string path = std::string(RIG_SOURCE_DIR) + "/configs/input/gamepad.yaml";
  const GamepadMapping file = LoadGamepadMapping(path);
  const GamepadMapping builtin = DefaultGamepadMapping();
  for (int s = 0; s < kCraneStickCount; ++s) {
    EXPECT_EQ(file.axes[s].control, builtin.axes[s].control) << CraneStickName(s);
    EXPECT_EQ(file.axes[s].sign, builtin.axes[s].sign) << CraneStickName(s);
    EXPECT_EQ(file.axes[s].shaping.deadzone, builtin.axes[s].shaping.deadzone) << CraneStickName(s);
    EXPECT_EQ(file.axes[s].shaping.expo, builtin.axes[s].shaping.expo) << CraneStickName(s);
  }
  EXPECT_EQ(file.dead_man, builtin.dead_man);
  EXPECT_EQ(file.e_stop, builtin.e_stop);
  EXPECT_EQ(file.tie, builtin.tie);
  EXPECT_EQ(file.release, builtin.release);
  EXPECT_EQ(file.source_file, path);
}

GamepadMapping Parse(const std::string& text) { return ParseGamepadMapping(YAML::Load(text), "pad.yaml"); }

// The ConfigError text for `text`, or "" if it parsed.
std::string ErrorOf(const std::string& text) {
  try {
    Parse(text);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

const char* kMinimal = "gamepad:\n  buttons: {dead_man: a, e_stop: b}\n";

TEST(GamepadMappingTest, MinimalFileHasNoAxesAndOptionalButtonsEmpty) {
  const GamepadMapping m = Parse(kMinimal);
  for (const AxisBinding& b : m.axes) EXPECT_TRUE(b.control.empty());
  EXPECT_EQ(m.dead_man, "a");
  EXPECT_EQ(m.e_stop, "b");
  EXPECT_TRUE(m.tie.empty());
  EXPECT_TRUE(m.release.empty());
}

TEST(GamepadMappingTest, AxisDefaultsAndValues) {
  const GamepadMapping m = Parse(
      "gamepad:\n"
      "  axes:\n"
      "    hoist_up: {control: lefttrigger}\n"
      "    boom_up: {control: righty, sign: -1, deadzone: 0.2, expo: 0.5}\n"
      "  buttons: {dead_man: righttrigger, e_stop: back, tie: x}\n");
  EXPECT_EQ(m.axes[kHoistUp].control, "lefttrigger");
  EXPECT_EQ(m.axes[kHoistUp].sign, 1);
  EXPECT_EQ(m.axes[kHoistUp].shaping.deadzone, AxisShaping().deadzone);
  EXPECT_EQ(m.axes[kHoistUp].shaping.expo, 0.0);
  EXPECT_EQ(m.axes[kBoomUp].sign, -1);
  EXPECT_EQ(m.axes[kBoomUp].shaping.deadzone, 0.2);
  EXPECT_EQ(m.axes[kBoomUp].shaping.expo, 0.5);
  EXPECT_TRUE(m.axes[kSlewLeft].control.empty());
  EXPECT_EQ(m.dead_man, "righttrigger");
  EXPECT_EQ(m.tie, "x");
}

TEST(GamepadMappingTest, UnknownKeysNameFileLineAndKey) {
  EXPECT_EQ(ErrorOf(std::string(kMinimal) + "joystick: {}\n"), "pad.yaml:3: key 'joystick': unknown key");
  EXPECT_EQ(ErrorOf("gamepad:\n  buttons: {dead_man: a, e_stop: b, horn: y}\n"),
            "pad.yaml:2: key 'gamepad.buttons.horn': unknown key");
  EXPECT_EQ(ErrorOf("gamepad:\n  axes:\n    hoist_up: {control: lefty, invert: true}\n"
                    "  buttons: {dead_man: a, e_stop: b}\n"),
            "pad.yaml:3: key 'gamepad.axes.hoist_up.invert': unknown key");
  EXPECT_EQ(ErrorOf("gamepad:\n  axes:\n    hoist: {control: lefty}\n"
                    "  buttons: {dead_man: a, e_stop: b}\n"),
            "pad.yaml:3: key 'gamepad.axes.hoist': unknown key");
}

TEST(GamepadMappingTest, BadValuesSayWhatIsAllowed) {
  const std::string buttons = "  buttons: {dead_man: a, e_stop: b}\n";
  EXPECT_EQ(ErrorOf("gamepad:\n  axes:\n    hoist_up: {control: lefty, sign: 0}\n" + buttons),
            "pad.yaml:3: key 'gamepad.axes.hoist_up.sign': expected 1 or -1");
  EXPECT_EQ(ErrorOf("gamepad:\n  axes:\n    hoist_up: {control: lefty, deadzone: 0.95}\n" + buttons),
            "pad.yaml:3: key 'gamepad.axes.hoist_up.deadzone': value 0.95 is outside the "
            "allowed range [0, 0.9]");
  EXPECT_EQ(ErrorOf("gamepad:\n  axes:\n    hoist_up: {control: lefty, expo: -0.1}\n" + buttons),
            "pad.yaml:3: key 'gamepad.axes.hoist_up.expo': value -0.1 is outside the allowed "
            "range [0, 1]");
  const std::string unknown_axis = ErrorOf("gamepad:\n  axes:\n    slew_left: {control: wheel}\n" + buttons);
  EXPECT_EQ(unknown_axis.rfind("pad.yaml:3: key 'gamepad.axes.slew_left.control': unknown "
                               "gamepad axis 'wheel' (allowed: leftx, lefty, ",
                               0),
            0u)
      << unknown_axis;
  const std::string unknown_button = ErrorOf("gamepad:\n  buttons: {dead_man: l2, e_stop: b}\n");
  EXPECT_EQ(unknown_button.rfind("pad.yaml:2: key 'gamepad.buttons.dead_man': unknown gamepad "
                                 "button 'l2' (allowed: a, b, ",
                                 0),
            0u)
      << unknown_button;
  EXPECT_EQ(ErrorOf("gamepad:\n  axes:\n    hoist_up: {sign: 1}\n" + buttons),
            "pad.yaml:3: key 'gamepad.axes.hoist_up.control': required key is missing");
}

TEST(GamepadMappingTest, RequiredButtonsAndDoubleBindings) {
  EXPECT_EQ(ErrorOf("gamepad:\n  buttons: {e_stop: b}\n"),
            "pad.yaml:2: key 'gamepad.buttons.dead_man': required key is missing");
  EXPECT_EQ(ErrorOf("gamepad:\n  axes: {}\n"), "pad.yaml:2: key 'gamepad.buttons': required key is missing");
  EXPECT_EQ(ErrorOf("gamepad:\n  buttons: {dead_man: a, e_stop: b, release: a}\n"),
            "pad.yaml:2: key 'gamepad.buttons.release': 'a' is already bound to "
            "gamepad.buttons.dead_man");
  EXPECT_EQ(ErrorOf("gamepad:\n  axes:\n    hoist_up: {control: lefty}\n"
                    "    boom_up: {control: lefty}\n  buttons: {dead_man: a, e_stop: b}\n"),
            "pad.yaml:4: key 'gamepad.axes.boom_up': control 'lefty' is already bound to "
            "gamepad.axes.hoist_up");
  // A trigger is either an axis or a button, not both.
  EXPECT_EQ(ErrorOf("gamepad:\n  axes:\n    hoist_up: {control: righttrigger}\n"
                    "  buttons: {dead_man: righttrigger, e_stop: b}\n"),
            "pad.yaml:4: key 'gamepad.buttons.dead_man': 'righttrigger' is already bound to "
            "gamepad.axes.hoist_up");
}

TEST(GamepadMappingTest, MissingFileAndSyntaxErrorNameTheFile) {
  try {
    LoadGamepadMapping("/nonexistent/pad.yaml");
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/pad.yaml: cannot open the file: not a readable file (it does not exist)");
  }
  const std::string path = ::testing::TempDir() + "/bad_pad.yaml";
  std::ofstream(path) << "gamepad:\n  buttons: {dead_man: a\n";
  try {
    LoadGamepadMapping(path);
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("YAML syntax error"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rig::console
