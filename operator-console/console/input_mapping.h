// Operator input shaping and the gamepad mapping file (configs/input/gamepad.yaml).
//
// Shaping of one stick axis, in this order:
//   1. NaN / infinite raw values become 0; finite ones are clamped to -1..1;
//   2. deadzone: |x| <= deadzone gives 0, the rest is rescaled so the output starts at 0 at the
//      edge of the deadzone and reaches 1 at full deflection (no jump at the edge);
//   3. expo: y = (1 - expo) * x + expo * x^3 (expo 0 linear, 1 pure cubic: fine control near
//      neutral, full speed still at full deflection);
//   4. sign (+1 or -1) from the mapping: SDL reads a stick pulled back as positive Y and stick
//      left as negative X; crane levers raise when pulled back.
//
// The mapping file, read strictly (unknown keys, unknown control names, a control or button
// used twice, and out-of-range numbers are ConfigErrors naming the file, line and key):
//
//   gamepad:
//     axes:                      # any subset of the four crane axes
//       hoist_up:       {control: lefty,  sign: 1, deadzone: 0.10, expo: 0.4}
//       slew_left:      {control: leftx,  sign: -1}           # deadzone 0.1, expo 0 by default
//       boom_up:        {control: righty, sign: 1}
//       travel_forward: {control: rightx, sign: 1}
//     buttons:                   # dead_man and e_stop are required, the others optional
//       dead_man: rightshoulder  # held = enable
//       e_stop: back             # press latches the e-stop (a second press changes nothing)
//       e_stop_reset: start      # held 1 s: resets the e-stop (then re-arm at neutral)
//       claim: y                 # press claims the crane (release: the keyboard's X)
//       tie: a                   # press sends a 0.5 s rigging_tie request
//       release: b
//
// Control names are SDL_GameController's (SDL_GameControllerGetAxisFromString / ...Button...):
// axes leftx lefty rightx righty lefttrigger righttrigger; buttons a b x y back guide start
// leftstick rightstick leftshoulder rightshoulder dpup dpdown dpleft dpright, and the two
// triggers as buttons (pressed above half travel). This file does not depend on SDL.
#pragma once

#include <string>
#include <vector>

#include "config/yaml_reader.h"

namespace rig::console {

struct AxisShaping {
  double deadzone = 0.1;  // fraction of full deflection, 0..0.9
  double expo = 0.0;      // 0..1
};

// Steps 1-3 above (no sign). Output in -1..1, odd in raw, monotonic, 0 inside the deadzone.
double ShapeAxis(double raw, const AxisShaping& shaping);

// Crane axes in operator sense, the order of the lcmt_operator_command fields.
enum CraneStick : int { kTravelForward = 0, kSlewLeft = 1, kBoomUp = 2, kHoistUp = 3 };
inline constexpr int kCraneStickCount = 4;
// "travel_forward", "slew_left", "boom_up", "hoist_up".
const char* CraneStickName(int stick);

struct AxisBinding {
  std::string control;  // SDL axis name; empty = this crane axis is not on the gamepad
  int sign = 1;         // +1 or -1
  AxisShaping shaping;
};

struct GamepadMapping {
  std::string source_file;                 // for messages; empty for the built-in default
  AxisBinding axes[kCraneStickCount];      // indexed by CraneStick
  std::string dead_man = "rightshoulder";  // SDL button names (or lefttrigger/righttrigger)
  std::string e_stop = "back";
  std::string e_stop_reset;  // empty: not on the gamepad
  std::string claim;
  std::string tie;
  std::string release;
};

// The mapping that configs/input/gamepad.yaml ships with, used when no file is found.
GamepadMapping DefaultGamepadMapping();

// Reads a mapping file. Throws config::ConfigError (file:line: key '...': why).
GamepadMapping LoadGamepadMapping(const std::string& path);
// The same from a parsed document; `file` is only used in messages.
GamepadMapping ParseGamepadMapping(const YAML::Node& root, const std::string& file);

// The names accepted for `control` and for buttons.
const std::vector<std::string>& GamepadAxisNames();
const std::vector<std::string>& GamepadButtonNames();

}  // namespace rig::console
