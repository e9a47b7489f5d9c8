// The tailing lift's load share against the rigid-body statics of the vessel, with the hoist
// lines' lean from plumb measured the way a lift supervisor would: from where the boom tips and
// the hooks are, not from the simulation's joints, joint forces or sling directions.
//
// Reference. The vessel with its hook blocks and spreader is one free body once it is off the
// saddles. On it act its weight at the centre of mass (the drawing's CoG in the load frame, put
// in the world by the vessel's reported pose), the rigging's weight, and each hoist rope's pull
// along its tip -> hook chord (tests/physics/fidelity_helpers.h: a straight line plus half the
// rope's weight at the hook). The rigging of a crane passes that pull to the vessel at its lugs
// (the main crane's two trunnions lie symmetrically about the lift plane, so their mean point
// carries their moment about the plane's normal). Moments about the tail lug give the main
// rope's tension and so the main crane's share of the vessel's weight; moments about the main
// lugs give the tail crane's share, independently. Their sum must come out 1 (vertical balance,
// the third equation), which checks the reference itself.
//
// Drive. Quasi-static: the main crane hoists toward each tilt and holds it; the tail crane
// travels to keep its hook a set distance ahead of or behind its boom tip (its line leaning up to
// about 2 deg, alternately toward and away from the main crane, so that the horizontal pulls
// carry moment) and hoists to hold the vessel's lowest point 1.6 m above the ground (clear of the
// 1 m saddles, which the 20 m vessel's tail end passes over). Each reading is taken once the
// vessel and both cranes have been still for 2 s. The ropes get viscous air damping (scenario
// sim.rope_damping_n_s_m), which settles the hook and spreader swing in tens of seconds instead
// of minutes and exerts no force at rest, and the elastic ropes and slings strong material
// damping (testing::DampForStatics), which settles their bounce; neither moves an equilibrium. The steel frame is left out: none of it is near the
// lift, and colliding against its members every step only costs run time.
//
// Tolerance 0.5 % of each crane's share. The worst errors measured are 0.11 %, on the tail's
// small share near vertical, where its moment about the main lugs is most sensitive to the
// rope-chord model (the hook's centre stands in for the rope's end, the sag is taken to first
// order); elsewhere they are below 0.03 %. 0.5 % leaves room for a rope model that settles a
// little differently. Each case checks that the comparison can fail: a reference that assumes
// plumb ropes misses by 2.9 % to 4.8 % at its worst tilt, one with the vessel's drawing wrong by
// 7 % to 18 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "config/rig_config.h"
#include "fidelity_helpers.h"
#include "physics/simulation.h"
#include "test_scenarios.h"

namespace rig::physics {
namespace {

using testing::MeasureRopeChord;
using testing::RiggingWeight_n;
using testing::RopeChord;
using testing::Sci;

const std::string kScenario = std::string(RIG_SOURCE_DIR) + "/configs/tailing_lift.yaml";
constexpr double kTolerance = 5e-3;  // on measured share / reference share
constexpr double kTiltsDeg[] = {5.0, 15.0, 30.0, 45.0, 60.0, 75.0, 85.0};
constexpr double kLean_m = 1.0;                // tail hook ahead of (+) or behind (-) its tip
constexpr double kRopeDamping_n_s_m = 3000.0;  // per rope bead, see the header
constexpr double kStill_s = 2.0;
constexpr double kClearance_m = 1.6;  // lowest point above the ground (saddles: 1 m high)
constexpr double kSettleTimeout_s = 150.0;

constexpr int kMain = 0;
constexpr int kTail = 1;

Eigen::Vector3d MeanLug(const LoadParams& load, const std::vector<std::string>& names) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const std::string& name : names) {
    for (const Lug& lug : load.lugs) {
      if (lug.name == name) sum += lug.position_load_m;
    }
  }
  return sum / static_cast<double>(names.size());
}

struct StaticsShares {
  double main = 0.0;  // share of the vessel's weight on the main crane's lugs
  double tail = 0.0;
  double horizontal = 0.0;  // |sum of the ropes' horizontal pulls| / weight (0 at rest)
  double plumb_main = 0.0;  // main share if both ropes hung plumb: lever arms only
};

// The statics of the header for the vessel as drawn in `drawn` (lugs, CoG, mass in the load
// frame), placed in the world by the simulation's load frame. `drawn` is the scenario's load for
// the reference, a deliberately wrong drawing for the checks that the reference can fail.
StaticsShares LugStatics(const Simulation& sim, const LoadParams& drawn) {
  const Scenario& s = sim.scenario();
  const Eigen::Matrix3d r = sim.suspension().Rotation(sim.suspension().load());
  const Eigen::Vector3d origin = sim.load_cog_world_m() - r * s.load.cog_load_m;  // load frame
  const Eigen::Vector3d cog = origin + r * drawn.cog_load_m;
  const Eigen::Vector3d normal = r.col(2).cross(Eigen::Vector3d::UnitZ()).normalized();  // lift plane
  const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  const double weight = drawn.mass_kg * s.sim.gravity_m_s2;
  Eigen::Vector3d lug[2];
  RopeChord rope[2];
  double hung[2];  // rigging and half rope below each straight rope, N
  for (int c : {kMain, kTail}) {
    lug[c] = origin + r * MeanLug(drawn, s.cranes[c].rigging.lugs);
    rope[c] = MeasureRopeChord(sim, c);
    hung[c] = RiggingWeight_n(s, c) + rope[c].half_rope_weight_n;
  }
  // Crane c's rope tension from the moments about the other crane's lugs, about the normal.
  auto tension = [&](int c) {
    const int other = 1 - c;
    const Eigen::Vector3d arm = lug[c] - lug[other];
    const double known = (arm.cross(hung[c] * down) + (cog - lug[other]).cross(weight * down)).dot(normal);
    return -known / arm.cross(rope[c].up).dot(normal);
  };
  const double t_main = tension(kMain), t_tail = tension(kTail);
  StaticsShares out;
  out.main = (t_main * rope[kMain].up.z() - hung[kMain]) / weight;
  out.tail = (t_tail * rope[kTail].up.z() - hung[kTail]) / weight;
  out.horizontal = (t_main * rope[kMain].up + t_tail * rope[kTail].up).head<2>().norm() / weight;
  const Eigen::Vector3d along = normal.cross(Eigen::Vector3d::UnitZ());
  out.plumb_main = (cog - lug[kTail]).dot(along) / (lug[kMain] - lug[kTail]).dot(along);
  return out;
}

// The tail crane's trainee and the main crane's hoist of the header (P laws with the gains of
// the shipped plan's keep_plumb and keep_clearance).
struct QuasiStaticDriver {
  double lean_m = 0.0;
  double clearance_m = 1.0;
  double tilt_deg = 0.0;

  void Apply(Simulation* sim) const {
    const Scenario& s = sim->scenario();
    const CraneReadings& tail = sim->readings(kTail);
    const double heading = s.cranes[kTail].crane.geometry.theta1_rad;
    const Eigen::Vector2d along(std::cos(heading), std::sin(heading));
    const double offset_m = (tail.hook_world_m - tail.boom.tip_world_m).head<2>().dot(along);
    const auto& axes = s.cranes[kTail].crane.axes;
    crane::OperatorCommand tail_cmd;
    tail_cmd.travel_forward = std::clamp(0.4 * (offset_m - lean_m) / axes[crane::kTravel].max_speed, -1.0, 1.0);
    const double too_high_m = sim->load_clearance_m() - clearance_m;
    tail_cmd.hoist_up = -std::clamp(0.5 * too_high_m / axes[crane::kHoist].max_speed, -1.0, 1.0);
    sim->SetCommand(kTail, tail_cmd);
    crane::OperatorCommand main_cmd;
    main_cmd.hoist_up = std::clamp(1.0 * (tilt_deg - sim->load_tilt_rad() * 180.0 / M_PI), -1.0, 1.0);
    sim->SetCommand(kMain, main_cmd);
  }

  bool Still(const Simulation& sim) const {
    const auto& vt = sim.control(kTail).joints.velocity;
    const auto& vm = sim.control(kMain).joints.velocity;
    return sim.load_speed_m_s() < 2e-3 && std::abs(vt[crane::kTravel]) < 1e-3 && std::abs(vt[crane::kHoist]) < 1e-3 &&
           std::abs(vm[crane::kHoist]) < 1e-3 && std::abs(sim.load_tilt_rad() * 180.0 / M_PI - tilt_deg) < 1.0;
  }
};

struct ShareReading {
  double tilt_deg = 0.0;
  double lean_m = 0.0;
  double measured_main = 0.0;  // the main crane's slings' vertical pull / the vessel's weight
  double measured_tail = 0.0;
  StaticsShares reference;
  StaticsShares wrong_drawing;
  bool settled = false;
  double settle_s = 0.0;
  int64_t contact_points = 0;
  std::string last_contact;  // the latest contact event's pair, when contact_points > 0
  double main_cable_deg = 0.0;
  double tail_cable_deg = 0.0;
};

struct LiftResult {
  std::vector<ShareReading> readings;
  std::string failure;
};

// Ties both rigs, lifts the vessel off its saddles and holds it at each tilt of kTiltsDeg.
LiftResult RunQuasiStaticLift(const Scenario& scenario, const LoadParams& wrong_drawing) {
  LiftResult out;
  Simulation sim(scenario);
  if (!sim.Tie(kMain) || !sim.Tie(kTail)) {
    out.failure = "slings do not reach their lugs";
    return out;
  }
  crane::OperatorCommand up;
  up.hoist_up = 0.5;
  while (sim.load_clearance_m() < kClearance_m) {  // on the saddles: 1 m; off them together
    sim.SetCommand(kMain, up);
    sim.SetCommand(kTail, up);
    if (!sim.Step() || sim.time_s() > 60.0) {
      out.failure = "lift-off: " + sim.stop_reason();
      return out;
    }
  }
  QuasiStaticDriver driver;
  driver.clearance_m = kClearance_m;
  double lean = -kLean_m;
  for (double tilt : kTiltsDeg) {
    driver.tilt_deg = tilt;
    driver.lean_m = lean;
    lean = -lean;
    const double start_s = sim.time_s();
    double still_s = 0.0;
    while (still_s < kStill_s && sim.time_s() - start_s < kSettleTimeout_s) {
      driver.Apply(&sim);
      if (!sim.Step()) {
        out.failure = "at tilt " + std::to_string(tilt) + ": " + sim.stop_reason();
        return out;
      }
      still_s = driver.Still(sim) ? still_s + sim.dt_s() : 0.0;
    }
    ShareReading r;
    r.tilt_deg = sim.load_tilt_rad() * 180.0 / M_PI;
    r.lean_m = driver.lean_m;
    r.measured_main = sim.SlingShareOfLoad(kMain);
    r.measured_tail = sim.SlingShareOfLoad(kTail);
    r.reference = LugStatics(sim, scenario.load);
    r.wrong_drawing = LugStatics(sim, wrong_drawing);
    r.settled = still_s >= kStill_s;
    r.settle_s = sim.time_s() - start_s;
    r.contact_points = sim.suspension().contacts().contact_points_last_step();
    if (r.contact_points > 0 && !sim.events().empty()) {
      const CollisionEvent& e = sim.events().back();
      r.last_contact = DescribeGeom(e.a, sim.crane_names()) + " - " + DescribeGeom(e.b, sim.crane_names());
    }
    r.main_cable_deg = MeasureRopeChord(sim, kMain).angle_from_vertical_rad * 180.0 / M_PI;
    r.tail_cable_deg = MeasureRopeChord(sim, kTail).angle_from_vertical_rad * 180.0 / M_PI;
    out.readings.push_back(r);
  }
  return out;
}

// The shipped tailing lift without its steel frame, with rope damping (see the header).
Scenario ShippedLift() {
  Scenario s = config::LoadScenario(kScenario);
  s.steel.clear();
  s.sim.rope_damping_n_s_m = kRopeDamping_n_s_m;
  testing::DampForStatics(&s);
  return s;
}

// Checks every reading of one lift; `wrong_what` names the wrong drawing.
void CheckLift(const LiftResult& run, const char* wrong_what) {
  ASSERT_TRUE(run.failure.empty()) << run.failure;
  ASSERT_EQ(run.readings.size(), std::size(kTiltsDeg));
  double worst = 0.0, worst_plumb = 0.0, worst_wrong = 0.0, worst_closure = 0.0;
  std::ostringstream table;
  table << "tilt deg, lean m, cable deg main/tail, measured main/tail, statics main/tail, plumb main, wrong main, s to "
           "settle\n";
  for (const ShareReading& r : run.readings) {
    SCOPED_TRACE(::testing::Message() << "tilt " << r.tilt_deg << " deg, tail lean " << r.lean_m << " m");
    EXPECT_TRUE(r.settled) << "not still within " << kSettleTimeout_s << " s";
    EXPECT_EQ(r.contact_points, 0) << "not a free body: " << r.last_contact;
    const double main_error = r.measured_main / r.reference.main - 1.0;
    const double tail_error = r.measured_tail / r.reference.tail - 1.0;
    EXPECT_NEAR(main_error, 0.0, kTolerance)
        << "main: measured " << r.measured_main << ", statics " << r.reference.main;
    EXPECT_NEAR(tail_error, 0.0, kTolerance)
        << "tail: measured " << r.measured_tail << ", statics " << r.reference.tail;
    // The reference's own third equation: vertical balance, and no net horizontal pull.
    const double closure = r.reference.main + r.reference.tail - 1.0;
    EXPECT_NEAR(closure, 0.0, kTolerance / 2);
    EXPECT_LT(r.reference.horizontal, kTolerance / 2);
    worst = std::max({worst, std::abs(main_error), std::abs(tail_error)});
    worst_closure = std::max(worst_closure, std::abs(closure));
    worst_plumb = std::max(worst_plumb, std::abs(r.measured_main / r.reference.plumb_main - 1.0));
    worst_wrong = std::max(worst_wrong, std::abs(r.measured_main / r.wrong_drawing.main - 1.0));
    table << r.tilt_deg << ", " << r.lean_m << ", " << r.main_cable_deg << "/" << r.tail_cable_deg << ", "
          << r.measured_main << "/" << r.measured_tail << ", " << r.reference.main << "/" << r.reference.tail << ", "
          << r.reference.plumb_main << ", " << r.wrong_drawing.main << ", " << r.settle_s << "\n";
  }
  // The comparison can fail: plumb ropes, or the wrong drawing, miss by far more somewhere.
  EXPECT_GT(worst_plumb, 3 * kTolerance) << "plumb-rope statics are not distinguished from the lean-corrected";
  EXPECT_GT(worst_wrong, 3 * kTolerance) << "a reference with " << wrong_what << " would pass";
  ::testing::Test::RecordProperty("worst_share_error", Sci(worst));
  ::testing::Test::RecordProperty("worst_closure", Sci(worst_closure));
  ::testing::Test::RecordProperty("worst_plumb_reference_error", Sci(worst_plumb));
  ::testing::Test::RecordProperty("worst_wrong_drawing_error", Sci(worst_wrong));
  std::printf("%s", table.str().c_str());
  std::printf("worst share error %.3g, closure %.3g; plumb reference %.3g, %s %.3g\n", worst, worst_closure,
              worst_plumb, wrong_what, worst_wrong);
}

// The shipped vessel (120 t, 30 m, CoG at the centre). Wrong drawing: the tail lug on the shell
// instead of on its 1 m stand-off.
TEST(TailingStaticsTest, ShippedVesselShareMatchesLugStaticsWithin0p5Percent) {
  const Scenario s = ShippedLift();
  LoadParams wrong = s.load;
  for (Lug& lug : wrong.lugs) {
    if (lug.name == "tail") lug.position_load_m.x() = -0.5 * s.load.diameter_m;
  }
  CheckLift(RunQuasiStaticLift(s, wrong), "the tail lug on the shell");
}

// The shipped vessel with its centre of mass 1.5 m toward the top and 0.3 m off the axis (toward
// the load frame's +x: the underside when lying, away from the tail lug). Wrong drawing: the CoG
// at the centre.
TEST(TailingStaticsTest, OffCentreCogShareMatchesLugStaticsWithin0p5Percent) {
  Scenario s = ShippedLift();
  s.load.cog_load_m = Eigen::Vector3d(0.3, 0.0, 1.5);
  LoadParams wrong = s.load;
  wrong.cog_load_m = Eigen::Vector3d::Zero();
  CheckLift(RunQuasiStaticLift(s, wrong), "the CoG at the centre");
}

// A second vessel: 156 t, 20 m long, its tail lug 4 m from the tail end (the shipped one sits
// 1 m from it), trunnions 1.5 m from the top; the cranes moved to keep their radii within their
// charts (main 16 m, tail 10 m). Wrong drawing: the tail lug 1 m from the end, as on the shipped
// vessel.
TEST(TailingStaticsTest, SecondVesselShareMatchesLugStaticsWithin0p5Percent) {
  Scenario s = ShippedLift();
  s.load.mass_kg = 156000.0;
  s.load.length_m = 20.0;
  s.load.lugs = {{"top-left", Eigen::Vector3d(0.0, -2.55, 8.5)},
                 {"top-right", Eigen::Vector3d(0.0, 2.55, 8.5)},
                 {"tail", Eigen::Vector3d(-3.25, 0.0, -6.0)}};
  s.saddles[0].center_m.x() = -6.0;
  s.saddles[1].center_m.x() = 6.0;
  s.cranes[kMain].crane.geometry.x0_m = 8.5 + 16.0;
  s.cranes[kTail].crane.geometry.x0_m = -6.0 - 10.0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (CraneSetup& c : s.cranes) c.initial_joints = {0.0, nan, nan, nan};
  ResolveInitialJoints(&s);
  LoadParams wrong = s.load;
  wrong.lugs[2].position_load_m.z() = -9.0;
  CheckLift(RunQuasiStaticLift(s, wrong), "the tail lug 1 m from the end");
}

}  // namespace
}  // namespace rig::physics
