// Modified-DH transforms (paper Eq. 1) and the crane chain of ../shared/paper/NOTES.md (Eq. 2).
//
// Frames: 0 = world, 1 = track (after travel), 2 = cabin, 3 = boom foot, 4 = boom tip. All
// lengths in m, angles in rad. Nothing here allocates except CraneDhLinks (a 3-element vector).
#include "crane/dh.h"

#include <cmath>

namespace rig::crane {

Eigen::Matrix4d ModifiedDhTransform(double alpha_prev_rad, double a_prev_m, double theta_rad,
                                    double d_m) {
  const double ct = std::cos(theta_rad);
  const double st = std::sin(theta_rad);
  const double ca = std::cos(alpha_prev_rad);
  const double sa = std::sin(alpha_prev_rad);
  Eigen::Matrix4d t;
  // Written out (Craig 1989, Eq. 3.6) rather than as a product of four 4x4 matrices: one call
  // per link per physics step, and the closed form is what the paper prints.
  t << ct, -st, 0.0, a_prev_m,           //
      st * ca, ct * ca, -sa, -sa * d_m,  //
      st * sa, ct * sa, ca, ca * d_m,    //
      0.0, 0.0, 0.0, 1.0;
  return t;
}

Eigen::Matrix4d ChainTransform(const Eigen::Matrix4d& base, const std::vector<DhLink>& links) {
  Eigen::Matrix4d t = base;
  for (const DhLink& link : links) {
    t = t * ModifiedDhTransform(link.alpha_prev_rad, link.a_prev_m, link.theta_rad, link.d_m);
  }
  return t;
}

Eigen::Matrix4d CraneBaseTransform(const CraneGeometry& geometry, double travel_m) {
  const double c1 = std::cos(geometry.theta1_rad);
  const double s1 = std::sin(geometry.theta1_rad);
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t(0, 0) = c1;
  t(0, 1) = -s1;
  t(1, 0) = s1;
  t(1, 1) = c1;
  t(0, 3) = geometry.x0_m + travel_m * c1;
  t(1, 3) = geometry.y0_m + travel_m * s1;
  t(2, 3) = geometry.z0_m;
  return t;
}

std::vector<DhLink> CraneDhLinks(const CraneGeometry& geometry, double slew_rad, double luff_rad) {
  constexpr double kHalfPi = 1.57079632679489661923;
  // 1 -> 2: slew ring at height d1; 2 -> 3: luff hinge offset a2 (radial) and d3 (lateral);
  // 3 -> 4: along the boom by d4.
  return {
      DhLink{0.0, 0.0, geometry.d1_m, slew_rad},
      DhLink{+kHalfPi, geometry.a2_m, geometry.d3_m, luff_rad},
      DhLink{-kHalfPi, 0.0, geometry.d4_m, 0.0},
  };
}

Eigen::Matrix4d BoomTipTransform(const CraneGeometry& geometry, double travel_m, double slew_rad,
                                 double luff_rad) {
  return ChainTransform(CraneBaseTransform(geometry, travel_m),
                        CraneDhLinks(geometry, slew_rad, luff_rad));
}

Eigen::Matrix4d BoomTipTransformEq2(const CraneGeometry& geometry, double travel_m, double slew_rad,
                                    double luff_rad) {
  const double c12 = std::cos(geometry.theta1_rad + slew_rad);
  const double s12 = std::sin(geometry.theta1_rad + slew_rad);
  const double c3 = std::cos(luff_rad);
  const double s3 = std::sin(luff_rad);
  const double x0 = geometry.x0_m + travel_m * std::cos(geometry.theta1_rad);
  const double y0 = geometry.y0_m + travel_m * std::sin(geometry.theta1_rad);
  const double z0 = geometry.z0_m;
  const double a2 = geometry.a2_m;
  const double d1 = geometry.d1_m;
  const double d3 = geometry.d3_m;
  const double d4 = geometry.d4_m;
  Eigen::Matrix4d t;
  t << c12 * c3, -s12, -c12 * s3, c12 * (a2 - s3 * d4) + s12 * d3 + x0,  //
      s12 * c3, c12, -s12 * s3, s12 * (a2 - s3 * d4) - c12 * d3 + y0,    //
      s3, 0.0, c3, c3 * d4 + d1 + z0,                                    //
      0.0, 0.0, 0.0, 1.0;
  return t;
}

}  // namespace rig::crane
