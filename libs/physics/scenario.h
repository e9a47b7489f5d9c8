// The loaded scenario: everything that is constant during a session (the model, in MuJoCo's
// sense). Built from configs/ by libs/config, then never modified.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "crane/crane_params.h"
#include "physics/steel_scene.h"

namespace rig::physics {

// Hook block, spreader bar and slings of one crane: crane -> rope -> hook -> spreader -> lugs.
struct RiggingParams {
  Eigen::Vector3d hook_block_size_m = Eigen::Vector3d(1.0, 0.8, 1.6);  // box, z = rope axis
  double spreader_length_m = 0.0;     // 0 = no spreader bar: slings hang from the hook
  double spreader_mass_kg = 0.0;
  double spreader_section_m = 0.5;    // square section of the bar
  double sling_length_m = 3.0;        // spreader end (or hook bottom) to lug
  std::vector<std::string> lugs;      // load lugs this crane's slings tie to (1 or 2)
  // Each sling: a wire-rope sling, elastic and tension-only (it goes slack and pushes nothing).
  double sling_ea_n = 2.0e8;          // axial stiffness E * A of one sling leg; k = EA / length
  double sling_damping_s = 0.002;     // material damping, stiffness-proportional: c = this * k (s)
  double sling_radius_m = 0.05;       // collision capsule radius
};

// The hoist line of one crane: `falls` parts of one wire reeved between the boom tip sheaves
// and the hook block. Line stiffness k = falls * EA / L for L of line paid out (the tip-to-hook
// distance), so k changes as the crane hoists; tension-only (a slack line folds).
struct RopeParams {
  double wire_ea_n = 5.0e7;       // E * A of the wire (e.g. 34 mm: about 520 mm^2 of steel, 1e11 Pa)
  int falls = 10;                 // parts of line carrying the hook block
  // Material damping, stiffness-proportional: c = damping_s * k, a damping ratio of
  // damping_s * omega / 2 for a mode at omega: 2 % at 3 Hz for the default, within the few per
  // cent reported for steel wire rope; the fast bead modes are damped hard.
  double damping_s = 0.002;       // s
  double drag_diameter_m = 0.2;   // projected width of the reeved line, for air drag
  double drag_coefficient = 1.2;  // of the line and the hook block (bluff bodies)
  double radius_m = 0.1;          // collision capsule radius of the reeved line
};

struct CraneSetup {
  crane::CraneParams crane;
  RiggingParams rigging;
  RopeParams rope;
  std::array<double, crane::kAxisCount> initial_joints{};  // axis sense (travel, slew, luff, rope)
};

struct Lug {
  std::string name;
  Eigen::Vector3d position_load_m = Eigen::Vector3d::Zero();  // in the load frame (z = axis)
};

// The lifted object: a cylindrical vessel. Load frame: origin at the centre of the cylinder,
// z along the axis from the tail (bottom) to the top.
struct LoadParams {
  std::string name = "vessel";
  double mass_kg = 120000.0;
  double length_m = 30.0;
  double diameter_m = 4.5;
  Eigen::Vector3d cog_load_m = Eigen::Vector3d::Zero();  // centre of mass, load frame
  Eigen::Vector3d initial_position_m = Eigen::Vector3d(0.0, 0.0, 3.25);  // cylinder centre, world
  double initial_heading_rad = 0.0;   // horizontal direction of the axis (tail -> top)
  double initial_tilt_rad = 0.0;      // axis above the horizontal
  double drag_coefficient = 0.8;      // cross-flow drag of the cylinder
  std::vector<Lug> lugs;
};

// Load frame -> world at t = 0: heading about world z, then the axis tilted up from horizontal.
inline Eigen::Matrix3d InitialLoadRotation(const LoadParams& p) {
  return (Eigen::AngleAxisd(p.initial_heading_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(M_PI / 2 - p.initial_tilt_rad, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

struct BoxSite {
  Eigen::Vector3d center_m = Eigen::Vector3d::Zero();  // world
  Eigen::Vector3d size_m = Eigen::Vector3d::Ones();
};

struct WindParams {
  double speed_m_s = 0.0;          // steady wind speed at the load
  double direction_rad = 0.0;      // direction the wind blows TOWARD, from world +x, CCW
  double air_density_kg_m3 = 1.225;
};

// Control-safety rules of the session (the scenario's `safety:` section).
struct SafetyParams {
  bool e_stop_holds_shared_load = true;  // one e-stop latches every crane while both hang on the load
  double release_max_load_share = 0.05;  // a crane's rigging may be released only while its slings
                                         // carry at most this share of the load's weight
  bool tandem_block = true;              // the LMI blocks load-raising motions of a crane whose
                                         // tandem_factor x hook load exceeds its chart, while both
                                         // cranes carry the load
};

// Clearance warnings (the scenario's `clearance:` section): least distances of the load, hooks,
// ropes and booms to the steel and to the other crane (physics/clearance.h).
struct ClearanceParams {
  double watch_m = 20.0;    // searched out to this distance; beyond it "nothing within watch_m"
  double warning_m = 3.0;   // a part this close is shown amber and raises a warning
  double alarm_m = 1.0;     // this close: red, an alarm at every station
  // Measured every period_s of simulation time (every step if it is below dt): 100 Hz, above
  // the 60 Hz the stations see them at; parts move a centimetre or less in between at 1 m/s.
  // Every step costs 2-40 us per step at 1 ms, up to as much as the physics inside the frame
  // (bench/RESULTS.md).
  double period_s = 0.01;
};

// Integrator and guard settings. Defaults are the ones the tests and benchmarks use.
struct SimParams {
  double dt_s = 1e-3;                 // fixed physics step
  double gravity_m_s2 = 9.80665;
  int rope_pieces = 10;               // bead bodies per hoist rope
  bool elastic_rope = true;           // rope_model: elastic (default) or rigid (the earlier model:
                                      // rigid links at erp/cfm, bilateral slings, bead spheres)
  double erp = 0.2;                   // ODE error reduction per step
  double cfm = 1e-10;                 // ODE constraint force mixing
  double contact_mu = 0.6;            // friction coefficient steel on steel / timber
  double contact_erp = 0.2;
  double contact_cfm = 1e-8;
  // ODE's cylinder-box collider returns the contact ring of a flat end in up to 8 points; fewer
  // keep an arc of it, and a vessel stood on its foundation then rocks on that arc, gaining
  // amplitude (seen with 4: +/-0.1 m at the top growing over a minute).
  int max_contacts_per_pair = 8;
  double guard_joint_error_m = 0.05;  // numerical guard: stop if any joint separates further
  double guard_energy_rise_j = 2.0e5; // numerical guard (elastic rope): stop if the mechanical energy rises this
                                      // far above what the inputs put in (tips, hoists, wind)
  double rope_damping_n_s_m = 0.0;    // viscous damping of rope beads against the air
};

struct Scenario {
  std::string name = "scenario";
  std::string source_file;            // for error messages
  SimParams sim;
  std::vector<CraneSetup> cranes;     // 0 = main, 1 = tail
  LoadParams load;
  std::vector<BoxSite> saddles;
  BoxSite foundation;                 // set-down target: top centre = center_m + size_m.z/2
  WindParams wind;
  SafetyParams safety;
  ClearanceParams clearance;
  std::vector<SteelElement> steel;    // generated from the scene file
  std::string scene_file;
};

}  // namespace rig::physics
