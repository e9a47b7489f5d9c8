// Derived crane figures from the joint values (manipulation model).
#pragma once

#include <Eigen/Dense>

#include "crane/crane_params.h"

namespace rig::crane {

struct BoomPose {
  Eigen::Matrix4d world_T_tip = Eigen::Matrix4d::Identity();  // frame 4 -> world
  Eigen::Matrix4d world_T_foot = Eigen::Matrix4d::Identity(); // frame 3 -> world (luff hinge)
  Eigen::Vector3d tip_world_m = Eigen::Vector3d::Zero();      // boom tip sheave
  Eigen::Vector3d foot_world_m = Eigen::Vector3d::Zero();     // boom foot pin
  Eigen::Vector3d slew_axis_world_m = Eigen::Vector3d::Zero();  // slew axis at z0 (after travel)
  double boom_angle_rad = 0.0;     // above the horizontal: pi/2 - theta3
  double working_radius_m = 0.0;   // horizontal distance slew axis -> boom tip
};

// joints indexed by Axis (travel, slew, luff, hoist), axis sense.
BoomPose ComputeBoomPose(const CraneGeometry& geometry, const std::array<double, kAxisCount>& joints);

}  // namespace rig::crane
