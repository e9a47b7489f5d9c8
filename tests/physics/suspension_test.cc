// The suspension model against closed-form answers: pendulum periods, static rope tension and
// the load share of two vertical ropes.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

#include "physics/simulation.h"
#include "test_scenarios.h"

namespace rig::physics {
namespace {

using testing::DampForStatics;
using testing::StepFor;
using testing::EmptySite;
using testing::LuffForRadius;
using testing::TestCrane;

// A single crane with its hook hanging free on `rope_m` of rope, tip fixed.
Scenario HangingHook(double rope_m, double rope_kg_per_m, double hook_kg, double hook_size_m, int pieces) {
  Scenario s = EmptySite();
  s.sim.rope_pieces = pieces;
  CraneSetup c = TestCrane("main", 0.0, 0.0);
  c.crane.rope_mass_kg_per_m = rope_kg_per_m;
  c.crane.hook_block_mass_kg = hook_kg;
  c.rigging.hook_block_size_m = Eigen::Vector3d::Constant(hook_size_m);
  c.initial_joints = {0.0, 0.0, LuffForRadius(c.crane.geometry, 12.0), rope_m};
  s.cranes.push_back(c);
  return s;
}

// Lowest swing mode of the discrete chain: N point beads on N+1 massless links of length l
// hanging from a fixed point, ending in a rigid box hook (mass M, ball at its top, centre c
// below, inertia I about the swing axis). Coordinates: link angles and the hook's own angle.
// Returns omega (rad/s) and the mode shape.
std::pair<double, Eigen::VectorXd> ChainLowestMode(int beads, double link_m, double bead_kg, double hook_kg,
                                                   double c_m, double inertia_kg_m2, double g) {
  const int n = beads + 2;  // beads + 1 link angles + hook angle
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(n, n), stiff = Eigen::MatrixXd::Zero(n, n);
  auto add_point = [&](const Eigen::VectorXd& a, double m) { mass += m * a * a.transpose(); };
  for (int k = 0; k < beads; ++k) {  // bead k hangs below links 0..k
    Eigen::VectorXd a = Eigen::VectorXd::Zero(n);
    a.head(k + 1).setConstant(link_m);
    add_point(a, bead_kg);
  }
  Eigen::VectorXd a = Eigen::VectorXd::Zero(n);
  a.head(beads + 1).setConstant(link_m);
  a(n - 1) = c_m;
  add_point(a, hook_kg);
  mass(n - 1, n - 1) += inertia_kg_m2;
  for (int j = 0; j <= beads; ++j) {
    const double below = (beads - j) * bead_kg + hook_kg;  // mass hanging from link j
    stiff(j, j) = g * link_m * below;
  }
  stiff(n - 1, n - 1) = hook_kg * g * c_m;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(stiff, mass);
  return {std::sqrt(solver.eigenvalues()(0)), solver.eigenvectors().col(0)};
}

// Sets the chain of crane 0 to link angles theta (rad, about world y, + moves toward +x) and
// the hook angle phi, exactly respecting every link length, at rest.
void PoseChain(const Simulation& sim, const Eigen::VectorXd& angles) {
  const CraneRig& rig = sim.suspension().rig(0);
  const int beads = static_cast<int>(rig.beads.size());
  const double link = rig.rope_length_m / (beads + 1);
  Eigen::Vector3d p = sim.suspension().Position_m(rig.tip);
  for (int k = 0; k <= beads; ++k) {
    p += link * Eigen::Vector3d(std::sin(angles(k)), 0.0, -std::cos(angles(k)));
    if (k < beads) dBodySetPosition(rig.beads[k], p.x(), p.y(), p.z());
  }
  const double phi = angles(beads + 1);
  const Eigen::Vector3d center = p + rig.hook_half_height_m * Eigen::Vector3d(std::sin(phi), 0.0, -std::cos(phi));
  dBodySetPosition(rig.hook, center.x(), center.y(), center.z());
  dMatrix3 r;
  dRFromAxisAndAngle(r, 0, 1, 0, phi);
  dBodySetRotation(rig.hook, r);
}

// Period from upward zero crossings of the hook's x about its rest position.
double MeasurePeriod_s(Simulation* sim, double rest_x_m, int crossings_wanted, double max_time_s) {
  std::vector<double> crossings;
  double prev = sim->suspension().Position_m(sim->suspension().rig(0).hook).x() - rest_x_m;
  while (sim->time_s() < max_time_s && static_cast<int>(crossings.size()) < crossings_wanted) {
    EXPECT_TRUE(sim->Step()) << sim->stop_reason();
    const double x = sim->suspension().Position_m(sim->suspension().rig(0).hook).x() - rest_x_m;
    if (prev < 0.0 && x >= 0.0) crossings.push_back(sim->time_s() - sim->dt_s() * x / (x - prev));
    prev = x;
  }
  if (crossings.size() < 2) return -1.0;
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

TEST(PendulumTest, ChainPeriodMatchesLinearisedChainWithin0p1Percent) {
  const double rope = 20.0, rho = 40.0, hook = 2000.0, size = 0.8;
  const int pieces = 8;
  Scenario s = HangingHook(rope, rho, hook, size, pieces);
  Simulation sim(s);
  const double link = rope / (pieces + 1), bead = rho * rope / pieces;
  const double c = 0.5 * size, inertia = hook * (size * size + size * size) / 12.0;
  auto [omega, mode] = ChainLowestMode(pieces, link, bead, hook, c, inertia, s.sim.gravity_m_s2);
  const double rest_x = sim.suspension().Position_m(sim.suspension().rig(0).hook).x();
  const double amplitude = 0.01 / mode.cwiseAbs().maxCoeff();  // largest angle 0.01 rad
  PoseChain(sim, amplitude * mode);
  const double expected = 2.0 * M_PI / omega;
  const double measured = MeasurePeriod_s(&sim, rest_x, 6, 20.0 * expected);
  EXPECT_NEAR(measured / expected, 1.0, 1e-3) << "measured " << measured << " s, linearised chain " << expected
                                               << " s";
  // The rope's own mass matters here: the simple pendulum is off by far more than 0.1 %.
  const double simple = 2.0 * M_PI * std::sqrt((rope + c) / s.sim.gravity_m_s2);
  EXPECT_GT(std::abs(measured / simple - 1.0), 2e-3);
}

TEST(PendulumTest, NearMasslessRopeMatchesSimplePendulumWithin0p1Percent) {
  const double rope = 15.0, hook = 1000.0, size = 0.1;
  Scenario s = HangingHook(rope, 0.01, hook, size, 10);
  Simulation sim(s);
  const double rest_x = sim.suspension().Position_m(sim.suspension().rig(0).hook).x();
  Eigen::VectorXd angles = Eigen::VectorXd::Constant(12, 0.01);
  PoseChain(sim, angles);
  const double expected = 2.0 * M_PI * std::sqrt((rope + 0.5 * size) / s.sim.gravity_m_s2);
  const double measured = MeasurePeriod_s(&sim, rest_x, 6, 20.0 * expected);
  EXPECT_NEAR(measured / expected, 1.0, 1e-3) << "measured " << measured << " s, 2 pi sqrt(L/g) " << expected << " s";
}

TEST(StaticTensionTest, TopTensionEqualsWeightBelowWithin0p01Percent) {
  for (double rope : {8.0, 20.0, 34.0}) {  // the tip stands about 41 m up
    const double rho = 25.0, hook = 3500.0;
    Scenario s = HangingHook(rope, rho, hook, 1.0, 10);
    Simulation sim(s);
    for (int i = 0; i < 200; ++i) ASSERT_TRUE(sim.Step()) << sim.stop_reason();
    const double expected = (rho * rope + hook) * s.sim.gravity_m_s2;
    EXPECT_NEAR(sim.readings(0).hook_load_n / expected, 1.0, 1e-4) << "rope " << rope << " m";
  }
}

// A horizontal beam-like load hanging in the air from one or two cranes.
Scenario HangingLoad(double a_m, double b_m, bool two_cranes) {
  Scenario s = EmptySite();
  s.load.mass_kg = 50000.0;
  s.load.length_m = 20.0;
  s.load.diameter_m = 2.0;
  s.load.initial_position_m = Eigen::Vector3d(0.0, 0.0, 8.0);
  s.load.lugs = {{"a", Eigen::Vector3d(0.0, 0.0, a_m)}, {"b", Eigen::Vector3d(0.0, 0.0, -b_m)}};
  CraneSetup c1 = TestCrane("main", a_m + 15.0, 0.0);  // tip 15 m toward -x: above lug a
  c1.rigging.lugs = {"a"};
  s.cranes.push_back(c1);
  if (two_cranes) {
    CraneSetup c2 = TestCrane("tail", -b_m + 15.0, 30.0);
    c2.rigging.lugs = {"b"};
    s.cranes.push_back(c2);
  }
  ResolveInitialJoints(&s);
  return s;
}

TEST(LoadShareTest, TwoVerticalRopesMatchLeverArmsWithin0p1Percent) {
  for (auto [a, b] : {std::pair{5.0, 5.0}, std::pair{3.0, 7.0}, std::pair{8.0, 2.5}}) {
    Scenario s = HangingLoad(a, b, true);
    DampForStatics(&s);
    Simulation sim(s);
    ASSERT_TRUE(sim.Tie(0));
    ASSERT_TRUE(sim.Tie(1));
    std::string why;
    ASSERT_TRUE(StepFor(&sim, 5.0, &why)) << why;
    const double fa = sim.suspension().SlingForceOnLoad_n(0, 0).z();
    const double fb = sim.suspension().SlingForceOnLoad_n(1, 0).z();
    const double w = s.load.mass_kg * s.sim.gravity_m_s2;
    EXPECT_NEAR(fa / (w * b / (a + b)), 1.0, 1e-3) << "a=" << a << " b=" << b;
    EXPECT_NEAR(fb / (w * a / (a + b)), 1.0, 1e-3) << "a=" << a << " b=" << b;
    // Each crane's measured hook load adds its rope and hook block to its share.
    const double rigging0 = (s.cranes[0].crane.rope_mass_kg_per_m * sim.control(0).joints.position[crane::kHoist] +
                             s.cranes[0].crane.hook_block_mass_kg) *
                            s.sim.gravity_m_s2;
    EXPECT_NEAR(sim.readings(0).hook_load_n / (fa + rigging0), 1.0, 1e-3);
  }
}

TEST(StaticTensionTest, CraneCarryingLoadReadsEverythingBelowTheTip) {
  Scenario s = HangingLoad(4.0, 4.0, false);
  s.load.lugs = {{"a", Eigen::Vector3d(0.0, 0.0, 0.0)}};  // lug above the centre of mass
  s.load.lugs[0].position_load_m = Eigen::Vector3d(-1.0, 0.0, 0.0);  // on top of the shell
  s.cranes[0].crane.geometry.x0_m = 15.0;
  s.cranes[0].initial_joints = {0.0, NAN, NAN, NAN};
  ResolveInitialJoints(&s);
  DampForStatics(&s);
  Simulation sim(s);
  ASSERT_TRUE(sim.Tie(0));
  std::string why;
  ASSERT_TRUE(StepFor(&sim, 5.0, &why)) << why;
  const double rope = sim.control(0).joints.position[crane::kHoist];
  const double expected = (s.load.mass_kg + s.cranes[0].crane.hook_block_mass_kg +
                           s.cranes[0].crane.rope_mass_kg_per_m * rope) *
                          s.sim.gravity_m_s2;
  EXPECT_NEAR(sim.readings(0).hook_load_n / expected, 1.0, 1e-4);
}

}  // namespace
}  // namespace rig::physics
