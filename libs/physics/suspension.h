// The suspension model (paper 5.2 and 6): per crane a kinematic boom-tip body, the hoist rope
// as a chain of beads joined by elastic, tension-only links, the hook block, an optional spreader bar
// and slings to the lugs of one shared rigid load. Owns the ODE world, its bodies, joints and
// collision spaces. No LCM, no crane control: Simulation drives it.
//
// Rope: rope_pieces bead bodies, rope_pieces + 1 dJointTypeDBall links of equal rest length (tip
// -> bead 0 -> ... -> bead n-1 -> hook top). Hoisting changes the rest length each step. Each
// link is an elastic, tension-only spring-damper (rope.h): k = falls EA / (rest length), so the
// line's stiffness is falls EA / L for L paid out; c = damping_s k. Slings are the same with
// their own EA and damping. The line's collision shape is a capsule per link (on its lower body,
// moved to span the link before each collision pass), each sling's a capsule on the load.
// Rejected: slider joints between pieces (the paper's choice) — with ODE 0.16 they left the rope
// stretched under the 1e5 mass ratios here; distance joints on beads hoisted stably.
// sim.rope_model: rigid keeps the earlier model (rigid links at the world's ERP/CFM, bilateral
// slings, a sphere per bead) for comparison.
// Air drag (every step, wind-relative): the load's cross-flow drag at its centre of area (an
// off-centre CoG feels the moment), the hook block's and spreader's box drag, and each rope
// segment's cross-flow drag, half to each end.
// Energy: MechanicalEnergy_j() is kinetic + gravitational + spring energy; the work the tips and
// the air put in during a step is last_step_input_work_j(), for the simulation's energy guard.
// Integrator: dWorldStep (direct solver). Rejected: dWorldQuickStep, whose iterative solver left
// the rope stretched by centimetres at these mass ratios.
#pragma once

#include <ode/ode.h>

#include <Eigen/Dense>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "physics/contact.h"
#include "physics/geom_tag.h"
#include "physics/ode_world.h"
#include "physics/rope.h"
#include "physics/scenario.h"
#include "physics/steel_collision.h"

namespace rig::physics {

// Radius of the booms' collision capsules (a lattice boom's chords and lacing, as one tube).
inline constexpr double kBoomRadius_m = 0.6;

// Kinematic state of one rigid body, exactly as ODE stores it.
struct BodyState {
  std::array<double, 3> position{};
  std::array<double, 4> quaternion{};  // w, x, y, z
  std::array<double, 3> linear_velocity{};
  std::array<double, 3> angular_velocity{};
};

// What a renderer or a message needs to know about one dynamic body.
enum class BodyKind : int8_t { kRopePiece = 0, kHookBlock = 1, kSpreader = 2, kLoad = 3 };
struct BodyInfo {
  dBodyID body = nullptr;
  BodyKind kind = BodyKind::kRopePiece;
  int8_t crane_index = -1;
};

struct CraneRig {
  dBodyID tip = nullptr;                 // kinematic, driven by the manipulation model
  std::vector<dBodyID> beads;            // top to bottom
  dBodyID hook = nullptr;
  dBodyID spreader = nullptr;            // null when the crane has no spreader bar
  std::vector<LinkGeometry> rope_geometry;  // each rope link measured once before this step
  std::vector<ElasticLink> rope_links;   // [0] = bead 0 <-> tip, ..., [n] = hook top <-> bead n-1
                                         // (sized once: ODE holds the feedback addresses)
  std::vector<dGeomID> rope_geoms;       // elastic: a capsule per link; rigid: a sphere per bead
  dJointID hook_spreader = nullptr;      // ball joint hook bottom <-> spreader centre
  std::vector<ElasticLink> slings;       // per lug; joint null while not tied (sized once)
  std::vector<dGeomID> sling_geoms;      // capsule per sling on the load, disabled while not tied
  std::vector<double> sling_length_m;    // rigged (rest) length of each sling
  std::vector<Eigen::Vector3d> sling_top_body_m;  // sling top anchor in spreader (or hook) frame
  std::vector<int> lug_index;            // index into LoadParams::lugs
  double rope_length_m = 0.0;
  double hook_half_height_m = 0.0;
  std::vector<GeomTag> tags;             // stable storage for dGeomSetData
  std::vector<dGeomID> boom_geoms;       // kinematic capsules along the boom
};

class Suspension {
 public:
  // tips_world_m[i] and rope_lengths_m[i]: crane i's boom tip and rope length at t = 0. The rope
  // hangs plumb; the spreader is turned toward its lugs. Rigging is not tied.
  Suspension(const Scenario& scenario, const std::vector<Eigen::Vector3d>& tips_world_m,
             const std::vector<double>& rope_lengths_m, BroadPhase broad_phase);
  ~Suspension();
  Suspension(const Suspension&) = delete;
  Suspension& operator=(const Suspension&) = delete;

  // Drives crane i's tip from its current position to tip_next_world_m over the next step.
  void SetTipMotion(int crane, const Eigen::Vector3d& tip_next_world_m, double dt_s);
  // Wind at the site for the next steps (m/s, world; it blows toward this vector).
  void SetWind(const Eigen::Vector3d& wind_m_s) { wind_m_s_ = wind_m_s; }
  // Kinematic boom geoms: the boom axis from foot to tip for collision.
  void SetBoomLine(int crane, const Eigen::Vector3d& foot_world_m, const Eigen::Vector3d& tip_world_m);
  // Rope length reached at the end of the next step; also updates the bead masses.
  void SetRopeLength(int crane, double length_m);

  // Ties every sling of crane i to its lug at the current distance. Returns false if a lug is
  // further than max_distance_m away (nothing is tied then).
  bool Tie(int crane, double max_distance_m = 1.0);
  void Release(int crane);
  int TiedSlings(int crane) const;

  // Decides which links are taut, applies air drag, collides, steps the world by dt_s, empties
  // contacts. Events go to *contacts.
  void Step(double dt_s, double time_s, int64_t step);

  // Measurements after the last Step.
  double TopTension_n(int crane) const;              // rope tension at the boom tip
  Eigen::Vector3d SlingForceOnLoad_n(int crane, int sling) const;  // zero if not tied or slack
  double SlingTension_n(int crane, int sling) const;  // along the sling; zero if not tied or slack
  // Kinetic + gravitational (z = 0) + spring energy of every dynamic body and link now, J.
  double MechanicalEnergy_j() const;
  // Work the moving boom tips and the air did on the rig during the last step, J.
  double last_step_input_work_j() const { return step_input_work_j_; }
  Eigen::Vector3d LugWorld_m(int lug_index) const;
  // Where sling `sling` of crane `crane` hangs from (spreader end or hook bottom), world.
  Eigen::Vector3d SlingTopWorld_m(int crane, int sling) const;
  double MaxJointError_m() const;                    // worst departure from a joint's law now
  bool AllFinite() const;

  Eigen::Vector3d Position_m(dBodyID body) const;
  Eigen::Matrix3d Rotation(dBodyID body) const;
  dBodyID load() const { return load_; }
  const CraneRig& rig(int crane) const { return rigs_[crane]; }
  int crane_count() const { return static_cast<int>(rigs_.size()); }
  const std::vector<BodyInfo>& bodies() const { return bodies_; }
  // Pose of bodies()[i] for those outside the engine: position (m, world) and orientation as a
  // unit quaternion (w, x, y, z).
  void BodyPose(size_t i, Eigen::Vector3d* position_m, Eigen::Vector4d* quaternion_wxyz) const;
  ContactTracker& contacts() { return contacts_; }
  const ContactTracker& contacts() const { return contacts_; }
  double load_tilt_rad() const;  // load axis above the horizontal

  // Exact save/restore of every dynamic body (tips included). Joint topology (ties) and rope
  // lengths are restored by the caller through Tie/Release/SetRopeLength first.
  std::vector<BodyState> SaveBodies() const;
  void RestoreBodies(const std::vector<BodyState>& states);
  void RestoreSlings(int crane, const std::vector<double>& lengths_m, const std::vector<bool>& tied);
  std::vector<double> SlingLengths(int crane) const { return rigs_[crane].sling_length_m; }
  std::vector<bool> SlingsTied(int crane) const;

 private:
  void BuildCrane(int index, const CraneSetup& setup, const Eigen::Vector3d& tip,
                  double rope_length_m);
  void BuildLoad();
  void BuildSite();
  void BuildRope(int index, const CraneSetup& setup, const Eigen::Vector3d& tip, double rope_length_m);
  void MakeSling(int crane, int sling, double length_m);
  dBodyID SlingTopBody(int crane) const;
  void SetRopeSprings(int crane);
  // Before each step, in this order: measure every rope link once (rope_geometry) and switch the
  // elastic links taut or slack; move the capsules onto the links; add the air's forces.
  void UpdateTautLinks();
  void PlaceCapsules();
  void PlaceCapsule(dGeomID capsule, const Eigen::Vector3d& a_m, const Eigen::Vector3d& b_m, double radius_m);
  void ApplyAero();
  void AddDrag(dBodyID body, const Eigen::Vector3d& force_n, const Eigen::Vector3d& at_world_m);
  double TipWork_j(double dt_s) const;
  void CanonicalizeRotations();

  const Scenario& scenario_;
  OdeLibrary ode_library_;
  dWorldID world_ = nullptr;
  dSpaceID moving_space_ = nullptr;   // rigging, load, booms
  dSpaceID site_space_ = nullptr;     // ground, saddles, foundation
  dJointGroupID contact_group_ = nullptr;
  std::unique_ptr<SteelCollisionSet> steel_;
  std::vector<CraneRig> rigs_;
  dBodyID load_ = nullptr;
  std::vector<GeomTag> site_tags_;
  GeomTag load_tag_;
  std::vector<BodyInfo> bodies_;
  ContactTracker contacts_;
  bool elastic_ = true;             // scenario.sim.rope_model
  Eigen::Vector3d wind_m_s_ = Eigen::Vector3d::Zero();
  double aero_power_w_ = 0.0;       // drag and wind power at the start of the step
  double step_input_work_j_ = 0.0;
};

}  // namespace rig::physics
