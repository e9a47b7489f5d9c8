// The timeline of a virtual gamepad (tests and demonstrations without hardware): at given
// times after the window opened, set these SDL GameController axes and buttons. The window
// (window_ui.cc) plays it on an SDL virtual joystick, so it travels the same path as a real
// pad: SDL's game-controller layer, the mapping file, the shaping.
//
//   virtual_gamepad:
//     - {at_s: 1.0, buttons: {y: 1}}
//     - {at_s: 2.0, axes: {lefty: -0.8}, buttons: {rightshoulder: 1}}
//
// at_s: seconds, non-decreasing; axes: SDL axis names (GamepadAxisNames), -1..1; buttons: SDL
// button names (GamepadButtonNames, triggers excluded), 0 or 1. Read strictly (ConfigError with
// file:line, key and the rule).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace rig::console {

struct VirtualPadStep {
  double at_s = 0.0;
  std::vector<std::pair<std::string, double>> axes;  // SDL axis name, -1..1
  std::vector<std::pair<std::string, int>> buttons;  // SDL button name, 0 or 1
};

std::vector<VirtualPadStep> LoadVirtualGamepad(const std::string& path);

}  // namespace rig::console
