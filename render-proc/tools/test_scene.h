// The synthetic site of make-test-log: a steel frame on a grid, two crawler cranes and a
// vessel, as the messages physics-proc would publish. For tests and benchmarks only.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "crane_msgs/lcmt_scene_description.hpp"
#include "crane_msgs/lcmt_world_state.hpp"

namespace rig::render::testlog {

// Mirrors rig::physics::SteelFrameParams, so that the same numbers give the same frame.
struct FrameParams {
  double origin_m[3] = {40.0, 30.0, 0.0};  // grid corner (min x, min y), ground
  int bays_x = 10;
  int bays_y = 6;
  int storeys = 2;
  double bay_x_m = 8.0;
  double bay_y_m = 8.0;
  double storey_height_m = 4.0;
  double column_depth_m = 0.4, column_width_m = 0.4;
  double beam_depth_m = 0.5, beam_width_m = 0.25;
  int element_count = 0;  // 0 = the whole frame
};

// Members per storey: columns (nx+1)(ny+1), beams along x nx(ny+1), along y ny(nx+1).
int FrameCapacity(const FrameParams& params);

// The frame in erection order (storey by storey: columns, beams along x, beams along y),
// exactly as GenerateSteelFrame lays it out. Stops after element_count members.
std::vector<crane_msgs::lcmt_steel_element> GenerateFrame(const FrameParams& params);

// Reads bays_x, bays_y, storeys, element_count, bay_x_m, bay_y_m, storey_height_m,
// origin_m: [x, y, z] and column / beam: {depth_m: d, width_m: w} from a scene YAML file with a
// line-based ad-hoc parser (one key per line, wherever it is nested; other keys are ignored).
// False with *error if the file cannot be read or a value is not a number.
bool ReadFrameParamsFromYaml(const std::string& path, FrameParams* params, std::string* error);

// Scene chunks of at most `per_chunk` elements, all with the same header.
std::vector<crane_msgs::lcmt_scene_description> MakeSceneChunks(
    const std::vector<crane_msgs::lcmt_steel_element>& elements, int per_chunk);

// The world state at sim time t_s: the vessel lies (axis along +x) and rises slowly before
// 4 s and stands vertical at (15, 0, 16.5) from 4 s on. With alarms: a collision of the tail
// hook with steel members 5 and 6 during [2, 3) s and the main crane at LMI blocking during
// [3, 3.6) s.
crane_msgs::lcmt_world_state MakeWorldState(double t_s, int64_t step, bool alarms);

// Adds one clearance per part (load, then each crane's hook, rope and boom) to *world, as
// physics-proc reports them: the tail boom nearest (2.0 m from steel/40 (beam), warning level),
// the main hook 6.5 m from steel/5 (column), the others clear. For the HUD's nearest obstacle.
void AddClearances(crane_msgs::lcmt_world_state* world);

}  // namespace rig::render::testlog
