#include "console/input_mapping.h"

#include <algorithm>
#include <cmath>

namespace rig::console {
namespace {

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string Joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// Returns the line of the axis's entry, or -1 if the file does not bind it.
int ReadAxis(config::MapReader* axes, const char* stick, AxisBinding* out) {
  if (!axes->Has(stick)) return -1;
  config::MapReader a = axes->Map(stick);
  a.String("control", &out->control, true);
  if (!Contains(GamepadAxisNames(), out->control)) {
    a.Fail("control", "unknown gamepad axis '" + out->control + "' (allowed: " + Joined(GamepadAxisNames()) + ")");
  }
  a.Integer("sign", &out->sign, -1, 1);
  if (out->sign == 0) a.Fail("sign", "expected 1 or -1");
  a.Number("deadzone", &out->shaping.deadzone, 0.0, 0.9);
  a.Number("expo", &out->shaping.expo, 0.0, 1.0);
  a.Finish();
  return a.line();
}

// Reads one button name; `used` collects the names taken so far (axes included) with the key
// that took them, so that a control bound twice is reported at its second use.
void ReadButton(config::MapReader* buttons, const char* key, bool required, std::string* out,
                std::vector<std::pair<std::string, std::string>>* used) {
  if (!required && !buttons->Has(key)) {
    out->clear();
    return;
  }
  buttons->String(key, out, required);
  if (!Contains(GamepadButtonNames(), *out)) {
    buttons->Fail(key, "unknown gamepad button '" + *out + "' (allowed: " + Joined(GamepadButtonNames()) + ")");
  }
  for (const auto& [name, owner] : *used) {
    if (name == *out) buttons->Fail(key, "'" + *out + "' is already bound to " + owner);
  }
  used->emplace_back(*out, buttons->KeyPath(key));
}

}  // namespace

double ShapeAxis(double raw, const AxisShaping& shaping) {
  if (!std::isfinite(raw)) return 0.0;
  const double x = std::clamp(raw, -1.0, 1.0);
  const double dz = std::clamp(shaping.deadzone, 0.0, 0.99);
  const double magnitude = std::abs(x);
  if (magnitude <= dz) return 0.0;
  const double m = (magnitude - dz) / (1.0 - dz);
  const double e = std::clamp(shaping.expo, 0.0, 1.0);
  const double y = (1.0 - e) * m + e * m * m * m;
  return std::copysign(std::min(y, 1.0), x);
}

const char* CraneStickName(int stick) {
  switch (stick) {
    case kTravelForward:
      return "travel_forward";
    case kSlewLeft:
      return "slew_left";
    case kBoomUp:
      return "boom_up";
    case kHoistUp:
      return "hoist_up";
  }
  return "?";
}

const std::vector<std::string>& GamepadAxisNames() {
  static const std::vector<std::string> names = {"leftx", "lefty", "rightx", "righty", "lefttrigger", "righttrigger"};
  return names;
}

const std::vector<std::string>& GamepadButtonNames() {
  static const std::vector<std::string> names = {"a",
                                                 "b",
                                                 "x",
                                                 "y",
                                                 "back",
                                                 "guide",
                                                 "start",
                                                 "leftstick",
                                                 "rightstick",
                                                 "leftshoulder",
                                                 "rightshoulder",
                                                 "dpup",
                                                 "dpdown",
                                                 "dpleft",
                                                 "dpright",
                                                 "lefttrigger",
                                                 "righttrigger"};
  return names;
}

GamepadMapping DefaultGamepadMapping() {
  GamepadMapping m;
  m.axes[kHoistUp] = {"lefty", 1, {0.10, 0.4}};
  m.axes[kSlewLeft] = {"leftx", -1, {0.10, 0.4}};
  m.axes[kBoomUp] = {"righty", 1, {0.10, 0.3}};
  m.axes[kTravelForward] = {"rightx", 1, {0.15, 0.3}};
  m.dead_man = "rightshoulder";
  m.e_stop = "back";
  m.e_stop_reset = "start";
  m.claim = "y";
  m.tie = "a";
  m.release = "b";
  return m;
}

GamepadMapping ParseGamepadMapping(const YAML::Node& root_node, const std::string& file) {
  GamepadMapping m;
  m.source_file = file;
  config::MapReader root(root_node, file, "");
  config::MapReader pad = root.Map("gamepad");
  std::vector<std::pair<std::string, std::string>> used;  // control name, key that took it
  if (pad.Has("axes")) {
    config::MapReader axes = pad.Map("axes");
    std::vector<std::pair<int, int>> in_file_order;  // line, stick
    for (int s = 0; s < kCraneStickCount; ++s) {
      const int line = ReadAxis(&axes, CraneStickName(s), &m.axes[s]);
      if (line >= 0) in_file_order.emplace_back(line, s);
    }
    axes.Finish();
    // A control bound twice is reported where it is bound the second time.
    std::sort(in_file_order.begin(), in_file_order.end());
    for (const auto& [line, s] : in_file_order) {
      for (const auto& [name, owner] : used) {
        if (name == m.axes[s].control) {
          axes.Fail(CraneStickName(s), "control '" + name + "' is already bound to " + owner);
        }
      }
      used.emplace_back(m.axes[s].control, axes.KeyPath(CraneStickName(s)));
    }
  }
  config::MapReader buttons = pad.Map("buttons");
  ReadButton(&buttons, "dead_man", true, &m.dead_man, &used);
  ReadButton(&buttons, "e_stop", true, &m.e_stop, &used);
  ReadButton(&buttons, "e_stop_reset", false, &m.e_stop_reset, &used);
  ReadButton(&buttons, "claim", false, &m.claim, &used);
  ReadButton(&buttons, "tie", false, &m.tie, &used);
  ReadButton(&buttons, "release", false, &m.release, &used);
  buttons.Finish();
  pad.Finish();
  root.Finish();
  return m;
}

GamepadMapping LoadGamepadMapping(const std::string& path) {
  return ParseGamepadMapping(config::LoadYamlFile(path), path);
}

}  // namespace rig::console
