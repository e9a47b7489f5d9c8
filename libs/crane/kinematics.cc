// Boom pose and derived figures from the joint values (kinematics.h).
#include "crane/kinematics.h"

#include <cmath>

#include "crane/dh.h"

namespace rig::crane {

BoomPose ComputeBoomPose(const CraneGeometry& geometry,
                         const std::array<double, kAxisCount>& joints) {
  constexpr double kHalfPi = 1.57079632679489661923;
  const double travel_m = joints[kTravel];
  const double slew_rad = joints[kSlew];
  const double luff_rad = joints[kLuff];

  const std::vector<DhLink> links = CraneDhLinks(geometry, slew_rad, luff_rad);
  const Eigen::Matrix4d base = CraneBaseTransform(geometry, travel_m);
  // Chain built by hand so the foot (frame 3) comes out on the way to the tip (frame 4).
  Eigen::Matrix4d t = base;
  for (int i = 0; i < 2; ++i) {
    t = t * ModifiedDhTransform(links[i].alpha_prev_rad, links[i].a_prev_m, links[i].theta_rad,
                                links[i].d_m);
  }
  BoomPose pose;
  pose.world_T_foot = t;
  pose.world_T_tip = t * ModifiedDhTransform(links[2].alpha_prev_rad, links[2].a_prev_m,
                                             links[2].theta_rad, links[2].d_m);
  pose.foot_world_m = pose.world_T_foot.block<3, 1>(0, 3);
  pose.tip_world_m = pose.world_T_tip.block<3, 1>(0, 3);
  pose.slew_axis_world_m = base.block<3, 1>(0, 3);  // (X0 + travel c1, Y0 + travel s1, Z0)
  pose.boom_angle_rad = kHalfPi - luff_rad;
  pose.working_radius_m = std::hypot(pose.tip_world_m.x() - pose.slew_axis_world_m.x(),
                                     pose.tip_world_m.y() - pose.slew_axis_world_m.y());
  return pose;
}

}  // namespace rig::crane
