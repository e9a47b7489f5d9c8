// Craig's modified Denavit-Hartenberg transforms (paper Eq. 1) and the crane's chain (Eq. 2).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "crane/crane_params.h"

namespace rig::crane {

// One link of a modified-DH chain: i-1_T_i = RotX(alpha_prev) TransX(a_prev) RotZ(theta) TransZ(d).
struct DhLink {
  double alpha_prev_rad = 0.0;
  double a_prev_m = 0.0;
  double d_m = 0.0;
  double theta_rad = 0.0;
};

// i-1_T_i of Eq. 1.
Eigen::Matrix4d ModifiedDhTransform(double alpha_prev_rad, double a_prev_m, double theta_rad,
                                    double d_m);

// base * T(link 0) * T(link 1) * ...
Eigen::Matrix4d ChainTransform(const Eigen::Matrix4d& base, const std::vector<DhLink>& links);

// The crane's base transform 0_T_1 = Trans(X0 + travel cos th1, Y0 + travel sin th1, Z0) RotZ(th1).
Eigen::Matrix4d CraneBaseTransform(const CraneGeometry& geometry, double travel_m);

// The three DH links 1->2, 2->3, 3->4 of the NOTES.md table for the given slew and luff.
std::vector<DhLink> CraneDhLinks(const CraneGeometry& geometry, double slew_rad, double luff_rad);

// 0_T_4 (world <- boom tip) computed by the generic chain.
Eigen::Matrix4d BoomTipTransform(const CraneGeometry& geometry, double travel_m, double slew_rad,
                                 double luff_rad);

// 0_T_4 written out as the paper's Eq. 2 (with X0, Y0 shifted by travel). For tests.
Eigen::Matrix4d BoomTipTransformEq2(const CraneGeometry& geometry, double travel_m,
                                    double slew_rad, double luff_rad);

}  // namespace rig::crane
