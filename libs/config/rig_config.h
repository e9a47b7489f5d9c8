// Reading the rig's YAML files (configs/) into the structs of libs/crane and libs/physics.
// Every function throws ConfigError naming the file, the line, the key and the allowed range;
// unknown keys are errors.
#pragma once

#include <string>

#include "config/yaml_reader.h"
#include "physics/plan.h"
#include "physics/scenario.h"
#include "physics/steel_scene.h"

namespace rig::config {

// A scene file (configs/scenes/*.yaml) with a steel_frame section.
physics::SteelFrameParams LoadSteelFrame(const std::string& path);

// A scenario file; its `scene:` path is relative to the scenario file. The steel is generated
// and initial joints given as "auto" are resolved (physics::ResolveInitialJoints).
physics::Scenario LoadScenario(const std::string& path);

// A plan file. Crane names are checked against the scenario.
physics::Plan LoadPlan(const std::string& path, const physics::Scenario& scenario);

}  // namespace rig::config
