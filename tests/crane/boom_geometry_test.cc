// The boom pose of the manipulation model (crane::ComputeBoomPose) against a construction of
// the crane from its drawing, made of elementary rotations and translations with Eigen and
// nothing of the DH table or libs/crane/dh.*:
//
//   crane position on site (X0, Y0, Z0), track heading theta1 about the vertical,
//   travel t along the heading,
//   cabin slew about the vertical axis, the slew ring d1 above the track,
//   boom foot pin a2 from the slew axis along the cabin's x axis and d3 to its -y side,
//   boom of length d4 at the boom angle beta above the horizontal, in the cabin's x-z plane,
//   leaning toward the cabin's -x (the side the shipped cranes' negative a2 puts the foot on).
//
// These conventions are the ones docs/physics.md and ../shared/paper/NOTES.md state in words
// (the luff angle theta3 = 90 deg - beta is measured from the vertical). The construction is
// checked against the shipped cranes and random geometries, and every convention is checked to
// matter: a construction with any one of them wrong misses by far more than the tolerance.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "config/rig_config.h"
#include "crane/kinematics.h"

namespace rig::crane {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTolerance_m = 1e-9;  // positions within ~600 m of the origin
constexpr double kWrongMiss_m = 1e-2;  // a wrong convention must miss by at least this

// The crane built from its drawing: the tip frame (z along the boom, y along the luff hinge),
// the boom foot pin and the slew axis at ground level.
struct Construction {
  Eigen::Isometry3d world_T_tip = Eigen::Isometry3d::Identity();
  Eigen::Vector3d foot_world_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d slew_axis_world_m = Eigen::Vector3d::Zero();
};

// The drawing's conventions (the defaults); EveryWrongConventionMisses... changes one at a time.
struct Conventions {
  double slew_sense = 1.0;     // +1: counter-clockwise from above
  double lateral_sign = -1.0;  // d3 toward the cabin's -y
  double lean_sign = -1.0;     // boom leans toward the cabin's -x
  bool travel_along_heading = true;
  bool slew_ring_below_foot = true;
};

Construction Build(const CraneGeometry& g, const std::array<double, kAxisCount>& joints, const Conventions& c = {}) {
  using Eigen::AngleAxisd;
  using Eigen::Translation3d;
  using Eigen::Vector3d;
  const double beta = kPi / 2 - joints[kLuff];  // boom angle above the horizontal
  const Eigen::Isometry3d track(Translation3d(g.x0_m, g.y0_m, g.z0_m) * AngleAxisd(g.theta1_rad, Vector3d::UnitZ()));
  const Eigen::Isometry3d travelled = c.travel_along_heading
                                          ? track * Translation3d(joints[kTravel], 0.0, 0.0)
                                          : Translation3d(joints[kTravel], 0.0, 0.0) * track;  // along world x
  const Eigen::Isometry3d cabin(travelled * AngleAxisd(c.slew_sense * joints[kSlew], Vector3d::UnitZ()) *
                                Translation3d(0.0, 0.0, c.slew_ring_below_foot ? g.d1_m : 0.0));
  const Vector3d foot_cabin(g.a2_m, c.lateral_sign * g.d3_m, 0.0);
  // The boom's direction from its angle, and the tip frame: z along the boom, y along the luff
  // hinge (the cabin's y). The boom stands vertical at beta = 90 deg and is turned down toward
  // the lean side by 90 deg - beta about the hinge.
  const Vector3d boom_cabin(c.lean_sign * std::cos(beta), 0.0, std::sin(beta));
  const AngleAxisd lean(c.lean_sign * (kPi / 2 - beta), Vector3d::UnitY());
  Construction out;
  out.slew_axis_world_m = travelled.translation();
  out.foot_world_m = cabin * foot_cabin;
  out.world_T_tip = cabin * Translation3d(foot_cabin + g.d4_m * boom_cabin) * lean;
  return out;
}

// Largest difference between the construction and ComputeBoomPose, over tip pose, foot, slew
// axis, working radius and boom angle.
double Miss(const CraneGeometry& g, const std::array<double, kAxisCount>& joints, const Conventions& c = {}) {
  const BoomPose pose = ComputeBoomPose(g, joints);
  const Construction built = Build(g, joints, c);
  const Eigen::Vector3d tip = built.world_T_tip.translation();
  const Eigen::Vector3d arm = tip - built.slew_axis_world_m;
  double miss = (pose.world_T_tip - built.world_T_tip.matrix()).cwiseAbs().maxCoeff();
  miss = std::max(miss, (pose.tip_world_m - tip).norm());
  miss = std::max(miss, (pose.foot_world_m - built.foot_world_m).norm());
  miss = std::max(miss, (pose.world_T_foot.block<3, 1>(0, 3) - built.foot_world_m).norm());
  miss = std::max(miss, (pose.slew_axis_world_m - built.slew_axis_world_m).norm());
  miss = std::max(miss, std::abs(pose.working_radius_m - std::hypot(arm.x(), arm.y())));
  // Boom angle from the drawn foot -> tip line (rad, times the boom length: metres at the tip).
  const Eigen::Vector3d boom = tip - built.foot_world_m;
  miss = std::max(miss, g.d4_m * std::abs(std::sin(pose.boom_angle_rad) - boom.z() / g.d4_m));
  return miss;
}

// "1.2e-13": figures for the test log (RecordProperty) in a readable precision.
std::string Sci(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

std::vector<CraneGeometry> ShippedGeometries() {
  const physics::Scenario s = config::LoadScenario(std::string(RIG_SOURCE_DIR) + "/configs/tailing_lift.yaml");
  std::vector<CraneGeometry> out;
  for (const physics::CraneSetup& c : s.cranes) out.push_back(c.crane.geometry);
  return out;
}

CraneGeometry RandomGeometry(std::mt19937_64* rng) {
  std::uniform_real_distribution<double> site(-300.0, 300.0), heading(-kPi, kPi), unit(0.0, 1.0);
  CraneGeometry g;
  g.x0_m = site(*rng);
  g.y0_m = site(*rng);
  g.z0_m = (unit(*rng) - 0.5) * 20.0;
  g.theta1_rad = heading(*rng);
  g.d1_m = 1.0 + 5.0 * unit(*rng);
  g.a2_m = (unit(*rng) - 0.5) * 8.0;
  g.d3_m = (unit(*rng) - 0.5) * 3.0;
  g.d4_m = 10.0 + 140.0 * unit(*rng);
  return g;
}

std::array<double, kAxisCount> RandomJoints(std::mt19937_64* rng) {
  std::uniform_real_distribution<double> travel(-40.0, 40.0), slew(-2 * kPi, 2 * kPi);
  std::uniform_real_distribution<double> luff(-0.2, 1.6), hoist(1.0, 80.0);  // past both boom stops
  return {travel(*rng), slew(*rng), luff(*rng), hoist(*rng)};
}

TEST(BoomGeometryTest, ShippedCranesMatchTheDrawingWithin1Nanometre) {
  std::mt19937_64 rng(4417);
  const std::vector<CraneGeometry> cranes = ShippedGeometries();
  ASSERT_EQ(cranes.size(), 2u);
  for (size_t c = 0; c < cranes.size(); ++c) {
    double worst = 0.0;
    for (int i = 0; i < 2000; ++i) worst = std::max(worst, Miss(cranes[c], RandomJoints(&rng)));
    EXPECT_LT(worst, kTolerance_m) << "shipped crane " << c;
    RecordProperty("worst_miss_m_crane_" + std::to_string(c), Sci(worst));
  }
}

TEST(BoomGeometryTest, RandomGeometriesMatchTheDrawingWithin1Nanometre) {
  std::mt19937_64 rng(20100501);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const CraneGeometry g = RandomGeometry(&rng);
    for (int i = 0; i < 50; ++i) {
      const std::array<double, kAxisCount> joints = RandomJoints(&rng);
      const double miss = Miss(g, joints);
      ASSERT_LT(miss, kTolerance_m) << "geometry " << k << " joints (" << joints[0] << ", " << joints[1] << ", "
                                    << joints[2] << ")";
      worst = std::max(worst, miss);
    }
  }
  RecordProperty("worst_miss_m", Sci(worst));
}

// Drawn figures at two known configurations, without any matrix: a crane at (10, 20, 0) heading
// 90 deg (+y), travelled 5 m, slewed 90 deg left (the cabin's x now points along world -x), boom
// 50 m at 60 deg, its foot 2 m from the slew axis on the boom's side (a2 = -2) and 0.5 m lateral.
TEST(BoomGeometryTest, HandWorkedTipPositionsWithin1Nanometre) {
  CraneGeometry g;
  g.x0_m = 10.0;
  g.y0_m = 20.0;
  g.z0_m = 0.0;
  g.theta1_rad = kPi / 2;
  g.d1_m = 3.0;
  g.a2_m = -2.0;
  g.d3_m = 0.5;
  g.d4_m = 50.0;
  // Slew axis at (10, 25). Cabin x = world -x, cabin y = world -y. Boom toward cabin -x = world
  // +x: radius from the axis 2 + 50 cos 60 = 27 m along +x; d3 toward cabin -y = world +y.
  const BoomPose pose = ComputeBoomPose(g, {5.0, kPi / 2, kPi / 6, 10.0});
  EXPECT_NEAR(pose.tip_world_m.x(), 10.0 + 27.0, kTolerance_m);
  EXPECT_NEAR(pose.tip_world_m.y(), 25.0 + 0.5, kTolerance_m);
  EXPECT_NEAR(pose.tip_world_m.z(), 3.0 + 50.0 * std::sqrt(3.0) / 2.0, kTolerance_m);
  EXPECT_NEAR(pose.working_radius_m, std::hypot(27.0, 0.5), kTolerance_m);
  // Vertical boom, no slew: the tip straight above the foot; cabin x = world +y, so a2 = -2 puts
  // it 2 m toward world -y, and d3 0.5 m toward cabin -y = world +x.
  const BoomPose up = ComputeBoomPose(g, {0.0, 0.0, 0.0, 10.0});
  EXPECT_NEAR(up.tip_world_m.x(), 10.0 + 0.5, kTolerance_m);
  EXPECT_NEAR(up.tip_world_m.y(), 20.0 - 2.0, kTolerance_m);
  EXPECT_NEAR(up.tip_world_m.z(), 53.0, kTolerance_m);
}

// The comparison can fail: each convention of the drawing, got wrong on its own, moves the
// boom pose by more than 1 cm somewhere in the joint space of each geometry (the shipped cranes
// have d3 = 0, so the lateral sign is checked on the random geometries only).
TEST(BoomGeometryTest, EveryWrongConventionMissesByMoreThan1Centimetre) {
  struct Wrong {
    const char* what;
    std::function<void(Conventions*)> make;
    bool needs_lateral_offset;
  };
  const std::vector<Wrong> wrongs = {
      {"slew clockwise", [](Conventions* c) { c->slew_sense = -1.0; }, false},
      {"lateral offset to +y", [](Conventions* c) { c->lateral_sign = 1.0; }, true},
      {"boom leaning toward +x", [](Conventions* c) { c->lean_sign = 1.0; }, false},
      {"travel along world x", [](Conventions* c) { c->travel_along_heading = false; }, false},
      {"slew ring height left out", [](Conventions* c) { c->slew_ring_below_foot = false; }, false},
  };
  std::vector<CraneGeometry> geometries = ShippedGeometries();
  std::mt19937_64 rng(77);
  for (int k = 0; k < 5; ++k) geometries.push_back(RandomGeometry(&rng));
  for (CraneGeometry& g : geometries) {
    if (std::abs(g.theta1_rad) < 0.1) g.theta1_rad += 0.5;  // travel along x vs heading: differ
  }
  for (const Wrong& wrong : wrongs) {
    double least = 1e9;  // the smallest worst-case miss over the geometries
    int checked = 0;
    for (size_t k = 0; k < geometries.size(); ++k) {
      if (wrong.needs_lateral_offset && std::abs(geometries[k].d3_m) < 0.1) continue;
      ++checked;
      Conventions c;
      wrong.make(&c);
      double worst = 0.0;
      for (int i = 0; i < 50; ++i) worst = std::max(worst, Miss(geometries[k], RandomJoints(&rng), c));
      EXPECT_GT(worst, kWrongMiss_m) << wrong.what << " not detected on geometry " << k;
      least = std::min(least, worst);
    }
    EXPECT_GE(checked, 2) << wrong.what;
    std::string name = std::string("least_miss_m_") + wrong.what;
    std::replace(name.begin(), name.end(), ' ', '_');
    RecordProperty(name, Sci(least));
  }
  // And the right construction still matches on the headings moved above.
  for (const CraneGeometry& g : geometries) EXPECT_LT(Miss(g, RandomJoints(&rng)), kTolerance_m);
}

}  // namespace
}  // namespace rig::crane
