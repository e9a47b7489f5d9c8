// Helpers of the fidelity tests (label `fidelity`): what an engineer on site can measure of a
// hoist line, the boom tip and the hook, and nothing of the simulation's joints or forces.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <string>

#include "physics/simulation.h"

namespace rig::physics::testing {

// Crane `crane`'s hoist line as the straight chord from the boom tip to the hook block's centre,
// both from the world's readings (the manipulation model's tip, the hook body's position).
//
// A hanging rope sags: its direction turns from the top to the bottom as its own weight adds to
// the tension. To first order in (rope weight / tension) the chord lies along the force the rope
// carries halfway down, so the rope acts on what hangs below it as a straight massless line along
// the chord plus half its own weight hung at the hook; that is the model these tests use. What
// it leaves out (the sag's second order, the hook's centre standing in for the rope's end) shows
// in the errors each test's header reports.
struct RopeChord {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  // unit, hook -> tip
  double length_m = 0.0;                          // tip to the hook block's top
  double half_rope_weight_n = 0.0;                // hung at the hook
  double angle_from_vertical_rad = 0.0;
};

inline RopeChord MeasureRopeChord(const Simulation& sim, int crane) {
  const CraneReadings& r = sim.readings(crane);
  const CraneSetup& setup = sim.scenario().cranes[crane];
  const Eigen::Vector3d line = r.boom.tip_world_m - r.hook_world_m;
  RopeChord out;
  out.up = line.normalized();
  out.length_m = line.norm() - 0.5 * setup.rigging.hook_block_size_m.z();
  out.half_rope_weight_n = 0.5 * setup.crane.rope_mass_kg_per_m * out.length_m * sim.scenario().sim.gravity_m_s2;
  out.angle_from_vertical_rad = std::atan2(line.head<2>().norm(), line.z());
  return out;
}

// Weight of crane `crane`'s rigging that hangs from the rope: hook block and spreader bar, N.
inline double RiggingWeight_n(const Scenario& s, int crane) {
  return (s.cranes[crane].crane.hook_block_mass_kg + s.cranes[crane].rigging.spreader_mass_kg) * s.sim.gravity_m_s2;
}

// "1.23e-04": figures for the test log (RecordProperty) in a readable precision.
inline std::string Sci(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

}  // namespace rig::physics::testing
