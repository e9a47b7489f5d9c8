#include "console/virtual_gamepad.h"

#include <algorithm>

#include "config/yaml_reader.h"
#include "console/input_mapping.h"

namespace rig::console {
namespace {

bool Known(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

std::vector<VirtualPadStep> LoadVirtualGamepad(const std::string& path) {
  config::MapReader root(config::LoadYamlFile(path), path, "");
  std::vector<VirtualPadStep> steps;
  for (config::MapReader& entry : root.MapList("virtual_gamepad", true)) {
    VirtualPadStep step;
    entry.Number("at_s", &step.at_s, 0.0, 1e5, true);
    if (!steps.empty() && step.at_s < steps.back().at_s) entry.Fail("at_s", "times must not decrease");
    if (entry.Has("axes")) {
      config::MapReader axes = entry.Map("axes");
      for (const auto& item : entry.Raw("axes")) {
        const std::string name = item.first.as<std::string>();
        if (!Known(GamepadAxisNames(), name)) axes.Fail(name, "unknown gamepad axis");
        double value = 0.0;
        axes.Number(name, &value, -1.0, 1.0, true);
        step.axes.emplace_back(name, value);
      }
      axes.Finish();
    }
    if (entry.Has("buttons")) {
      config::MapReader buttons = entry.Map("buttons");
      for (const auto& item : entry.Raw("buttons")) {
        const std::string name = item.first.as<std::string>();
        if (!Known(GamepadButtonNames(), name) || name == "lefttrigger" || name == "righttrigger") {
          buttons.Fail(name, "unknown gamepad button (triggers are axes here)");
        }
        int value = 0;
        buttons.Integer(name, &value, 0, 1, true);
        step.buttons.emplace_back(name, value);
      }
      buttons.Finish();
    }
    entry.Finish();
    steps.push_back(step);
  }
  root.Finish();
  return steps;
}

}  // namespace rig::console
