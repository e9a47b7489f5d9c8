// The partly built steel frame: procedurally generated columns and beams on a grid.
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace rig::physics {

enum class SteelKind : int { kColumn = 0, kBeam = 1, kBrace = 2 };

struct SteelElement {
  int id = 0;                 // 0..n-1 in erection order
  SteelKind kind = SteelKind::kColumn;
  Eigen::Vector3d start_m = Eigen::Vector3d::Zero();  // member axis start, world
  Eigen::Vector3d end_m = Eigen::Vector3d::Zero();    // member axis end, world
  double depth_m = 0.4;       // section depth
  double width_m = 0.3;       // flange width
};

struct SteelSection {
  double depth_m = 0.4;
  double width_m = 0.3;
};

struct SteelFrameParams {
  Eigen::Vector3d origin_m = Eigen::Vector3d(40.0, 30.0, 0.0);  // grid corner (min x, min y), ground
  int bays_x = 10;                // bays along world x
  int bays_y = 6;                 // bays along world y
  int storeys = 8;
  double bay_x_m = 8.0;
  double bay_y_m = 8.0;
  double storey_height_m = 4.0;
  SteelSection column{0.4, 0.4};
  SteelSection beam{0.5, 0.25};
  int element_count = 0;          // members erected so far; 0 = the whole frame
};

// The most members one scene may hold. The shipped stress scene has 26,820; every member costs
// an ODE geom, a broad-phase entry and a render instance (10 million members took 5.6 GB), so a
// scene file asking for more is refused by libs/config before anything is generated.
constexpr int kMaxSteelFrameMembers = 200000;

// Members of the frame in erection order: storey by storey, each storey's columns, then its
// beams along x, then along y. Stops after element_count members (a partly built frame).
// Throws std::invalid_argument if the grid holds fewer than element_count members or any
// dimension is not positive.
std::vector<SteelElement> GenerateSteelFrame(const SteelFrameParams& params);

// Total members of the complete frame for the grid.
int SteelFrameCapacity(const SteelFrameParams& params);

struct Aabb {
  Eigen::Vector3d min_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_m = Eigen::Vector3d::Zero();
  bool Overlaps(const Aabb& other) const {
    return (min_m.array() <= other.max_m.array()).all() &&
           (other.min_m.array() <= max_m.array()).all();
  }
};

// Axes of a member's box as columns, world frame: x along the member (start -> end), z along
// the section depth (upright for a beam: world z made perpendicular to the axis; world x for a
// vertical member), y = z x x across the flange width. Half extents: length/2, width/2, depth/2.
// The collision box and the clearance monitor both use it.
Eigen::Matrix3d MemberAxes(const SteelElement& element);

// Axis-aligned box around the member's section swept along its axis.
Aabb ElementAabb(const SteelElement& element);

}  // namespace rig::physics
