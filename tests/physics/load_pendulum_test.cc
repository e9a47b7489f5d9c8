// A heavy load with an off-centre centre of mass swinging under one crane: its period against an
// independently linearised model of the hanging chain, in two swing planes.
//
// Reference. The hanging parts are a planar chain of rigid segments, each pinned to the one above
// (small angles phi_j from vertical):
//   the rope: rope_pieces beads of (rope mass / rope_pieces) on rope_pieces + 1 massless links of
//     equal length (the discretisation docs/physics.md states for the model);
//   the hook block: a box pinned at the centre of its top face (rope) and of its bottom (sling);
//   the sling: a massless link;
//   the load: a rigid body pinned at its lug, its centre of mass c below it, with the inertia of
//     a thin-walled shell about its centre of mass (docs/physics.md): m (r^2 / 2 + L^2 / 12)
//     about a transverse axis, m r^2 about its own axis.
// T = 1/2 sum m_i xdot_i^2 + I_i phidot_i^2 with x_i the horizontal position of each centre of
// mass, V = 1/2 g sum (m_j c_j + l_j M_below_j) phi_j^2; the lowest root of K v = omega^2 M v is
// the period. The model reads nothing of the simulation; the simulation is only started in the
// model's mode shape.
//
// The load is 20 t, 12 m long and 3 m across, its centre of mass 0.3 m off its axis and 1.5 m
// toward one end, hung from a lug on its shell straight above the centre of mass, 3 m of sling
// under the 2 t hook block and about 10 m of 10 kg/m rope. It is set swinging in the model's
// lowest mode (largest angle 0.01 rad) along its axis (the load pitches: transverse inertia) and
// across it (the load rolls: axial inertia); the two periods differ by 3.5 %.
//
// Tolerance 0.05 %, half the 0.1 % of the hook-only period tests (suspension_test.cc). The errors
// measured are about 0.02 % (the elastic rope's stretch under the load lengthens the pendulum by
// a few mm; ODE's step and the amplitude's second order add under 0.001 %). It can fail: each
// plane's period is checked to miss, by more than three times the tolerance, the model with the
// other plane's load inertia (3.4 % along, 3.5 % across), with a point-mass load (4.0 %, 0.46 %)
// and a simple pendulum to the load's centre of mass (2.9 %, 0.62 %).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <vector>

#include "fidelity_helpers.h"
#include "physics/simulation.h"
#include "test_scenarios.h"

namespace rig::physics {
namespace {

using testing::EmptySite;
using testing::Sci;
using testing::TestCrane;

constexpr double kTolerance = 5e-4;  // on measured period / model period

// One rigid segment of the hanging chain, hanging from the pin at the bottom of the one above.
struct Segment {
  double length_m = 0.0;  // top pin to the pin of the next segment
  double mass_kg = 0.0;
  double cog_m = 0.0;          // centre of mass below the top pin
  double inertia_kg_m2 = 0.0;  // about the centre of mass, about the swing axis
};

struct Mode {
  double omega_rad_s = 0.0;
  Eigen::VectorXd shape;  // segment angles
};

Mode LowestMode(const std::vector<Segment>& chain, double g) {
  const int n = static_cast<int>(chain.size());
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(n, n), stiffness = Eigen::MatrixXd::Zero(n, n);
  double below_kg = 0.0;
  for (int j = n - 1; j >= 0; --j) {
    stiffness(j, j) = g * (chain[j].mass_kg * chain[j].cog_m + chain[j].length_m * below_kg);
    below_kg += chain[j].mass_kg;
  }
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd a = Eigen::VectorXd::Zero(n);  // x_i = a . phi
    for (int j = 0; j < i; ++j) a(j) = chain[j].length_m;
    a(i) = chain[i].cog_m;
    mass += chain[i].mass_kg * a * a.transpose();
    mass(i, i) += chain[i].inertia_kg_m2;
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(stiffness, mass);
  return {std::sqrt(solver.eigenvalues()(0)), solver.eigenvectors().col(0)};
}

enum class Plane { kAlongAxis, kAcrossAxis };

// The load's axis lies along world y, square to the crane's boom (which stands in the x-z plane,
// its tip above the lug), so that the load swings clear of the boom both ways.
Scenario HeavyOffCentreLoad() {
  Scenario s = EmptySite();
  s.load.mass_kg = 20000.0;
  s.load.length_m = 12.0;
  s.load.diameter_m = 3.0;
  s.load.cog_load_m = Eigen::Vector3d(0.3, 0.0, 1.5);           // load x is down while level
  s.load.initial_position_m = Eigen::Vector3d(0.0, 0.0, 21.5);  // cylinder centre
  s.load.initial_heading_rad = M_PI / 2;
  s.load.lugs = {{"top", Eigen::Vector3d(-1.5, 0.0, 1.5)}};  // on the shell above the CoG
  CraneSetup c = TestCrane("main", 22.0, 1.5);               // tip above the lug at y = 1.5
  c.rigging.lugs = {"top"};
  s.cranes.push_back(c);
  ResolveInitialJoints(&s);
  return s;
}

// Horizontal unit along which the load swings in `plane`.
Eigen::Vector3d SwingDirection(const Scenario& s, Plane plane) {
  const double h = s.load.initial_heading_rad + (plane == Plane::kAlongAxis ? 0.0 : M_PI / 2);
  return Eigen::Vector3d(std::cos(h), std::sin(h), 0.0);
}

// The chain of the header for swinging in `plane`. load_inertia_kg_m2: < 0 the shell's own
// about the swing axis, 0 a point-mass load (merged with the sling into one massless link).
std::vector<Segment> Chain(const Scenario& s, Plane plane, double load_inertia_kg_m2 = -1.0) {
  const CraneSetup& c = s.cranes[0];
  const LoadParams& load = s.load;
  const int pieces = s.sim.rope_pieces;
  const double rope_m = c.initial_joints[crane::kHoist];
  const double link_m = rope_m / (pieces + 1);
  const double bead_kg = c.crane.rope_mass_kg_per_m * rope_m / pieces;
  std::vector<Segment> chain;
  chain.reserve(pieces + 4);
  for (int k = 0; k < pieces; ++k) chain.push_back({link_m, bead_kg, link_m, 0.0});
  chain.push_back({link_m, 0.0, 0.0, 0.0});  // last link, onto the hook's top
  // The hook block (world-aligned at rest) turns about the horizontal square to the swing.
  const Eigen::Vector3d box = c.rigging.hook_block_size_m;
  const Eigen::Vector3d e = SwingDirection(s, plane);
  const double side = std::abs(e.x()) * box.x() + std::abs(e.y()) * box.y();
  const double hook_kg = c.crane.hook_block_mass_kg;
  chain.push_back({box.z(), hook_kg, 0.5 * box.z(), hook_kg * (side * side + box.z() * box.z()) / 12.0});
  // Lug straight above the CoG: their offsets from the axis along load x, which points down.
  const double lug_above_cog_m = load.cog_load_m.x() - load.lugs[0].position_load_m.x();
  const double sling_m = c.rigging.sling_length_m;
  if (load_inertia_kg_m2 == 0.0) {
    chain.push_back({sling_m + lug_above_cog_m, load.mass_kg, sling_m + lug_above_cog_m, 0.0});
    return chain;
  }
  chain.push_back({sling_m, 0.0, 0.0, 0.0});
  // Swinging along the axis the load pitches about a transverse axis, across it it rolls.
  const double r = 0.5 * load.diameter_m;
  const double shell = plane == Plane::kAlongAxis ? load.mass_kg * (0.5 * r * r + load.length_m * load.length_m / 12.0)
                                                  : load.mass_kg * r * r;
  chain.push_back({0.0, load.mass_kg, lug_above_cog_m, load_inertia_kg_m2 > 0.0 ? load_inertia_kg_m2 : shell});
  return chain;
}

// Poses the rig of crane 0 in the mode shape `angles` (Chain's order) in the vertical plane of
// the horizontal unit `e`, exactly on every link length, at rest.
void PoseInMode(const Simulation& sim, const std::vector<Segment>& chain, const Eigen::VectorXd& angles,
                const Eigen::Vector3d& e) {
  const Suspension& susp = sim.suspension();
  const CraneRig& rig = susp.rig(0);
  const int beads = static_cast<int>(rig.beads.size());
  const Eigen::Vector3d axis = e.cross(Eigen::Vector3d::UnitZ());  // turns -z toward +e
  auto hang = [&](double phi) { return Eigen::Vector3d(std::sin(phi) * e - std::cos(phi) * Eigen::Vector3d::UnitZ()); };
  auto turn = [&](double phi) { return Eigen::AngleAxisd(phi, axis).toRotationMatrix(); };
  auto set_rotation = [](dBodyID body, const Eigen::Matrix3d& r) {
    dMatrix3 m;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) m[i * 4 + j] = r(i, j);
      m[i * 4 + 3] = 0.0;
    }
    dBodySetRotation(body, m);
  };
  Eigen::Vector3d p = susp.Position_m(rig.tip);
  for (int k = 0; k <= beads; ++k) {
    p += chain[k].length_m * hang(angles(k));
    if (k < beads) dBodySetPosition(rig.beads[k], p.x(), p.y(), p.z());
  }
  const int hook = beads + 1, sling = beads + 2, load = beads + 3;
  const Eigen::Vector3d hook_center = p + chain[hook].cog_m * hang(angles(hook));
  dBodySetPosition(rig.hook, hook_center.x(), hook_center.y(), hook_center.z());
  set_rotation(rig.hook, turn(angles(hook)) * susp.Rotation(rig.hook));
  p += chain[hook].length_m * hang(angles(hook));
  p += chain[sling].length_m * hang(angles(sling));  // the lug
  const Eigen::Vector3d cog = p + chain[load].cog_m * hang(angles(load));
  dBodySetPosition(susp.load(), cog.x(), cog.y(), cog.z());
  set_rotation(susp.load(), turn(angles(load)) * susp.Rotation(susp.load()));
}

// Period from upward zero crossings of the hook's displacement along e about its rest position.
double MeasurePeriod_s(Simulation* sim, const Eigen::Vector3d& rest_m, const Eigen::Vector3d& e, int crossings_wanted,
                       double max_time_s) {
  std::vector<double> crossings;
  auto along = [&] { return (sim->readings(0).hook_world_m - rest_m).dot(e); };
  double prev = along();
  while (sim->time_s() < max_time_s && static_cast<int>(crossings.size()) < crossings_wanted) {
    if (!sim->Step()) {
      ADD_FAILURE() << sim->stop_reason();
      return -1.0;
    }
    const double x = along();
    if (prev < 0.0 && x >= 0.0) crossings.push_back(sim->time_s() - sim->dt_s() * x / (x - prev));
    prev = x;
  }
  if (crossings.size() < 2) return -1.0;
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

struct PeriodCase {
  double measured_s = 0.0;
  double model_s = 0.0;
  double other_plane_s = 0.0;  // the model with the other plane's load inertia
  double point_load_s = 0.0;   // the model with the load as a point mass at its CoG
  double simple_s = 0.0;       // 2 pi sqrt(l / g), l from the tip to the load's CoG
};

PeriodCase Swing(Plane plane) {
  const Scenario s = HeavyOffCentreLoad();
  const double g = s.sim.gravity_m_s2;
  const Plane other = plane == Plane::kAlongAxis ? Plane::kAcrossAxis : Plane::kAlongAxis;
  const std::vector<Segment> chain = Chain(s, plane);
  const Mode mode = LowestMode(chain, g);
  PeriodCase out;
  out.model_s = 2.0 * M_PI / mode.omega_rad_s;
  out.other_plane_s = 2.0 * M_PI / LowestMode(Chain(s, plane, Chain(s, other).back().inertia_kg_m2), g).omega_rad_s;
  out.point_load_s = 2.0 * M_PI / LowestMode(Chain(s, plane, 0.0), g).omega_rad_s;
  double l = 0.0;
  for (const Segment& seg : chain) l += seg.length_m;
  out.simple_s = 2.0 * M_PI * std::sqrt((l + chain.back().cog_m) / g);

  Simulation sim(s);
  EXPECT_TRUE(sim.Tie(0));
  const Eigen::Vector3d rest = sim.readings(0).hook_world_m;
  const Eigen::Vector3d e = SwingDirection(s, plane);
  const Eigen::VectorXd angles = 0.01 / mode.shape.cwiseAbs().maxCoeff() * mode.shape;
  PoseInMode(sim, chain, angles, e);
  out.measured_s = MeasurePeriod_s(&sim, rest, e, 6, 10.0 * out.model_s);
  // The pose puts each elastic rope link at its plumb stretch; the swing changes the tensions by
  // a fraction of a per cent, the links' lengths by about 0.1 mm from what their law gives.
  EXPECT_LT(sim.max_joint_error_m(), 5e-4) << "the pose broke a joint";
  return out;
}

void Check(const PeriodCase& p, const char* plane) {
  EXPECT_NEAR(p.measured_s / p.model_s, 1.0, kTolerance)
      << plane << ": measured " << p.measured_s << " s, linearised chain " << p.model_s << " s";
  // Can fail: the other plane's inertia, a point-mass load or a simple pendulum is told apart.
  EXPECT_GT(std::abs(p.measured_s / p.other_plane_s - 1.0), 3 * kTolerance) << plane << ": other plane's inertia";
  EXPECT_GT(std::abs(p.measured_s / p.point_load_s - 1.0), 3 * kTolerance) << plane << ": point-mass load";
  EXPECT_GT(std::abs(p.measured_s / p.simple_s - 1.0), 3 * kTolerance) << plane << ": simple pendulum";
  std::printf(
      "%s: measured %.5f s, model %.5f s (%+.4f %%); other plane's inertia %.4f s, point load %.4f s, "
      "simple pendulum %.4f s\n",
      plane, p.measured_s, p.model_s, 100 * (p.measured_s / p.model_s - 1.0), p.other_plane_s, p.point_load_s,
      p.simple_s);
  ::testing::Test::RecordProperty("period_error", Sci(p.measured_s / p.model_s - 1.0));
}

TEST(LoadPendulumTest, OffCentreHeavyLoadSwingingAlongItsAxisMatchesLinearisedChainWithin0p05Percent) {
  Check(Swing(Plane::kAlongAxis), "along the axis");
}

TEST(LoadPendulumTest, OffCentreHeavyLoadSwingingAcrossItsAxisMatchesLinearisedChainWithin0p05Percent) {
  Check(Swing(Plane::kAcrossAxis), "across the axis");
}

}  // namespace
}  // namespace rig::physics
