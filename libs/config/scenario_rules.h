// Rules of the scenario and scene files that tie several values together (the range of a single
// value is checked where it is read, in rig_config.cc). Each rule lives here once and states
// itself in its error: ConfigError "file:line: key 'path': <what is wrong>; <the rule>".
// Every function takes the MapReader of the map that holds the offending key, so that the error
// names the file, the line and the key path.
#pragma once

#include <string>
#include <vector>

#include "config/yaml_reader.h"
#include "crane/crane_params.h"
#include "physics/scenario.h"
#include "physics/steel_scene.h"

namespace rig::config {

// The farthest a lug may lie from the surface of the load's cylinder, outside or inside: a lug
// or trunnion stands off the shell by its own length (the shipped tailing lug by 1 m), never by
// several metres.
constexpr double kMaxLugStandOff_m = 1.5;

// load_chart_t of crane_map: radii strictly increasing and capacity never rising with radius.
void CheckLoadChart(const MapReader& crane_map, const std::vector<crane::LoadChartPoint>& chart);

// rigging.lugs: 1 or 2 names, each a lug of the load, none listed twice.
void CheckRiggingLugs(const MapReader& rigging, const std::vector<std::string>& lugs, const physics::LoadParams& load);

// cranes[i] is the map that setups[i] was read from: every name non-empty, no two alike.
void CheckCraneNames(const std::vector<MapReader>& cranes, const std::vector<physics::CraneSetup>& setups);

// lugs[i] is the map that load.lugs[i] was read from: names non-empty and unique, and each lug
// within kMaxLugStandOff_m of the cylinder's surface.
void CheckLoadLugs(const std::vector<MapReader>& lugs, const physics::LoadParams& load);

// load's cog_m inside the cylinder.
void CheckCentreOfMass(const MapReader& load, const physics::LoadParams& params);

// Initial joints of the crane read from crane_map within its axis limits. Joints still NaN (an
// unresolved "auto") are skipped: call it before physics::ResolveInitialJoints for the values
// given in the file, and after it for the resolved ones.
void CheckInitialJoints(MapReader crane_map, const physics::CraneSetup& setup);

// Steps per period of the fastest hook bounce a scenario may have (see CheckStepResolvesRope).
constexpr int kStepsPerHookBounce = 20;

// The step (sim.dt_s, read from `where` under `key`) must resolve every crane's stiffest hook
// bounce with the elastic rope: the hook block alone on the shortest line its hoist allows,
// k = falls EA / L_min, omega = sqrt(k / m_hook), at least kStepsPerHookBounce steps per period.
// (ODE's spring-damper rows are implicit and stay stable at any step; a longer step damps the
// bounce away and with it the snatch loads the LMI must read.)
void CheckStepResolvesRope(const MapReader& where, const std::string& key, const physics::Scenario& scenario);

// steel_frame: at most physics::kMaxSteelFrameMembers members (checked before anything is
// generated), and element_count no more than the grid holds.
void CheckSceneSize(const MapReader& frame, const physics::SteelFrameParams& params);

}  // namespace rig::config
