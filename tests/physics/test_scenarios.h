// Small scenarios built in code for the physics tests, so each test states its own numbers.
#pragma once

#include <cmath>
#include <limits>
#include <string>

#include "physics/scenario.h"
#include "physics/simulation.h"

namespace rig::physics::testing {

// A crane at (x0, y0) heading 0 whose boom tip stands at working radius `radius_m` in the -x
// direction (slew 0) with a boom of `boom_m`; generous limits, a flat 500 t chart.
inline CraneSetup TestCrane(const std::string& name, double x0_m, double y0_m, double boom_m = 40.0) {
  CraneSetup s;
  s.crane.name = name;
  s.crane.geometry.x0_m = x0_m;
  s.crane.geometry.y0_m = y0_m;
  s.crane.geometry.d1_m = 3.0;
  s.crane.geometry.a2_m = -1.5;
  s.crane.geometry.d4_m = boom_m;
  s.crane.axes[crane::kTravel] = {-50.0, 50.0, 0.2, 0.1};
  s.crane.axes[crane::kSlew] = {-M_PI, M_PI, 0.02, 0.01};
  s.crane.axes[crane::kLuff] = {0.05, 1.3, 0.01, 0.005};
  s.crane.axes[crane::kHoist] = {1.0, 100.0, 0.2, 0.1};
  s.crane.hook_block_mass_kg = 2000.0;
  s.crane.rope_mass_kg_per_m = 10.0;
  s.crane.load_chart = {{2.0, 500000.0}, {60.0, 500000.0}};
  s.rigging.hook_block_size_m = Eigen::Vector3d(0.8, 0.6, 1.2);
  s.rigging.sling_length_m = 3.0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.initial_joints = {0.0, nan, nan, nan};
  return s;
}

// Luff angle theta3 that puts the tip at `radius_m` from the slew axis (d3 = 0).
inline double LuffForRadius(const crane::CraneGeometry& g, double radius_m) {
  return std::asin((radius_m + g.a2_m) / g.d4_m);
}

// A crane at (0, y_m) heading +y (travel along world y) with a 30 m boom slewed to world -x, its
// hook hanging 5 m above the ground at (-10.5, y_m) under its tip.
inline CraneSetup CraneWithHookAt(const std::string& name, double y_m) {
  CraneSetup c = TestCrane(name, 0.0, y_m, 30.0);
  c.crane.geometry.theta1_rad = M_PI / 2;
  const double luff = LuffForRadius(c.crane.geometry, 10.5);
  const double tip_z = std::cos(luff) * 30.0 + 3.0;
  c.initial_joints = {0.0, -M_PI / 2, luff, tip_z - 5.0 - 0.6};
  return c;
}

// A site with no steel, no saddles and a small load parked far away on the ground.
inline Scenario EmptySite() {
  Scenario s;
  s.name = "test";
  s.source_file = "test";
  s.load.mass_kg = 1000.0;
  s.load.length_m = 2.0;
  s.load.diameter_m = 1.0;
  s.load.initial_position_m = Eigen::Vector3d(200.0, 200.0, 0.5);
  s.foundation.center_m = Eigen::Vector3d(300.0, 300.0, 0.5);
  s.foundation.size_m = Eigen::Vector3d(2.0, 2.0, 1.0);
  return s;
}

// Statics tests: the elastic rope and slings of every crane damped hard (a damping ratio near 1
// on the hook's bounce instead of about 2 %), so that the bounce after a tie dies within a few
// seconds of simulation. Damping changes no static equilibrium; the dynamics tests keep the
// shipped damping.
inline void DampForStatics(Scenario* s) {
  for (CraneSetup& c : s->cranes) {
    c.rope.damping_s = 0.1;
    c.rigging.sling_damping_s = 0.05;
  }
}

// An 8 t, 12 m x 3 m cylinder (drag coefficient 0.8) hanging on one sling from a lug on top of
// its shell, above its centre of mass, its axis along world x, 6.5 m above the ground, from a crane
// at (15, 0) whose boom points along -x; the tip about 27 m of rope above the hook. The hoist
// line has no drag of its own (the load's drag is the whole side load); no wind yet.
inline Scenario LoadHangingOnOneSling() {
  Scenario s = EmptySite();
  s.sim.rope_damping_n_s_m = 3000.0;
  s.load.mass_kg = 8000.0;
  s.load.length_m = 12.0;
  s.load.diameter_m = 3.0;
  s.load.drag_coefficient = 0.8;
  s.load.initial_position_m = Eigen::Vector3d(0.0, 0.0, 8.0);
  s.load.lugs = {{"top", Eigen::Vector3d(-1.5, 0.0, 0.0)}};  // load -x is up while it lies level
  CraneSetup c = TestCrane("main", 15.0, 0.0);
  c.rigging.lugs = {"top"};
  c.rope.drag_coefficient = 0.0;
  s.cranes.push_back(c);
  ResolveInitialJoints(&s);
  return s;
}

// Steps `sim` for `seconds` of simulation; false (with the stop reason in *why) if it stopped.
inline bool StepFor(Simulation* sim, double seconds, std::string* why = nullptr) {
  const auto steps = static_cast<int64_t>(std::llround(seconds / sim->dt_s()));
  for (int64_t i = 0; i < steps; ++i) {
    if (!sim->Step()) {
      if (why != nullptr) *why = sim->stop_reason();
      return false;
    }
  }
  return true;
}

}  // namespace rig::physics::testing
