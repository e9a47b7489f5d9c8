// One dual-crane site: the manipulation models of every crane driving one shared suspension
// model, with the load moment indicator, a numerical guard and exact save/restore.
//
// Model vs state: the Scenario is constant and must outlive the Simulation. SimState (returned
// by Save) is everything that evolves; Restore(Save()) continues bit-identically.
// Threading: not thread-safe; one owner thread calls everything.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "crane/axis_control.h"
#include "crane/kinematics.h"
#include "crane/lmi.h"
#include "crane/load_chart.h"
#include "physics/clearance.h"
#include "physics/faults.h"
#include "physics/scenario.h"
#include "physics/suspension.h"

namespace rig::physics {

// Control inputs and joint state of one crane (part of SimState).
struct CraneControl {
  crane::JointState joints;
  crane::OperatorCommand command;  // latest accepted command, operator sense, sanitised
  bool held = false;               // link lost / not armed: motions ramp to zero, brakes hold
  bool e_stop = false;             // motions stopped at once
  bool brake_slipping = false;     // the hoist brake slipped in the last step (faults.h)
  bool slew_drifting = false;      // the failed slew brake let the crane turn in the last step
  crane::CommandStats command_stats;
};

// Running figures of one crane over the session (part of SimState).
// Peaks of the hook load come in two kinds: the dynamic peak of the raw rope tension (snatches,
// bounces, braking included) and the quasi-static peak of the filtered reading the LMI judges.
struct CraneStats {
  double max_hook_load_n = 0.0;       // dynamic peak: raw rope tension at the tip
  double max_hook_load_time_s = 0.0;  // when the peak happened
  double max_capacity_pct = 0.0;      // raw, as published: the 1e9 of a step not rated included
  double max_filtered_hook_load_n = 0.0;  // quasi-static peak: the LMI's filtered reading
  double max_filtered_hook_load_time_s = 0.0;
  double max_rated_capacity_pct = 0.0;     // raw, over the steps within the chart's radius range
  double max_filtered_capacity_pct = 0.0;  // filtered, over the steps within the chart's range
  double lmi_warning_s = 0.0;
  double lmi_blocked_s = 0.0;
  int64_t lmi_block_switches = 0;   // changes of the LMI state into or out of blocking
  double lmi_first_block_s = -1.0;  // when the LMI first blocked, -1 if never
  double lmi_not_rated_s = 0.0;     // time outside the chart's radius range
  double tandem_exceeded_s = 0.0;
  double max_cable_angle_rad = 0.0;
  double min_working_radius_m = 1e9;
  double max_working_radius_m = 0.0;
  double travel_distance_m = 0.0;  // path length travelled on the tracks
  double released_at_s = -1.0;     // when its rigging was let go, -1 if never
};

// Figures derived from the state after each step (what lcmt_crane_state carries).
struct CraneReadings {
  crane::BoomPose boom;
  Eigen::Vector3d hook_world_m = Eigen::Vector3d::Zero();
  double hook_load_n = 0.0;       // rope tension at the boom tip this step (raw, = lmi.hook_load_n)
  double cable_angle_rad = 0.0;   // hoist line from vertical
  crane::LmiReading lmi;          // raw and filtered load, % of chart, state, blocked motions
  int tied_slings = 0;
};

struct SimState {
  double time_s = 0.0;
  int64_t step = 0;
  std::vector<CraneControl> cranes;
  std::vector<CraneStats> stats;
  std::vector<crane::LmiMemory> lmi;  // per crane: the hook-load window and the LMI's latches
  std::vector<std::vector<double>> sling_lengths_m;
  std::vector<std::vector<bool>> slings_tied;
  std::vector<BodyState> bodies;
  double max_joint_error_m = 0.0;
  // Energy ledger of the guard: the change of mechanical energy during the steps minus the work
  // the tips and the air did (J). Dissipation (rope and contact damping, drag, the integrator)
  // lowers it; a rise of more than guard_energy_rise_j above its lowest value has no physical
  // cause and stops the run.
  double energy_unexplained_j = 0.0;
  double energy_unexplained_min_j = 0.0;
  double max_energy_rise_j = 0.0;
  size_t events_seen = 0;
  int64_t clash_count = 0;
  std::vector<ClearanceRecord> clearance_least;  // per clearance part, over the run
  std::vector<Fault> faults;          // every fault added, active or not (faults.h)
  bool stopped = false;
  std::string stop_reason;
};

class Simulation {
 public:
  explicit Simulation(const Scenario& scenario, BroadPhase broad_phase = BroadPhase::kOwnQuadTree);
  // The simulation keeps a reference to its scenario: a temporary would dangle.
  explicit Simulation(Scenario&& scenario, BroadPhase broad_phase = BroadPhase::kOwnQuadTree) = delete;

  // Commands. Values are sanitised (non-finite -> 0, clamped to -1..1) and counted.
  void SetCommand(int crane, const crane::OperatorCommand& command);
  void SetHeld(int crane, bool held);
  void SetEStop(int crane, bool e_stop);
  bool Tie(int crane);   // false if the slings do not reach their lugs
  // Lets go of the crane's rigging, unless its slings carry more than
  // scenario.safety.release_max_load_share of the load's weight (then false, nothing changes).
  bool Release(int crane);

  // Faults (faults.h). AddFault returns its id; throws std::invalid_argument with the reason for
  // a fault that FaultProblem refuses, one that starts in the past, or beyond kMaxFaults.
  // ClearFault ends one now (false for an unknown id or one already ended). A fault acts from
  // the step at or after its start_s.
  static constexpr size_t kMaxFaults = 64;  // per session: each step scans them all
  int AddFault(const Fault& fault);
  bool ClearFault(int id);
  const std::vector<Fault>& faults() const { return state_.faults; }
  // The wind acting now (scenario steady wind plus wind faults), m/s, world.
  Eigen::Vector3d wind_m_s() const { return WindAt(state_.time_s); }

  // Advances one fixed step. Returns false once the numerical guard has stopped the run (NaN, a
  // joint further than SimParams::guard_joint_error_m from its law, or energy rising by more than
  // guard_energy_rise_j with no input to explain it); see stop_reason().
  bool Step();

  const Scenario& scenario() const { return scenario_; }
  double time_s() const { return state_.time_s; }
  int64_t step_count() const { return state_.step; }
  double dt_s() const { return scenario_.sim.dt_s; }
  int crane_count() const { return static_cast<int>(scenario_.cranes.size()); }
  int CraneIndex(const std::string& name) const;  // -1 if unknown
  const CraneReadings& readings(int crane) const { return readings_[crane]; }
  const CraneControl& control(int crane) const { return state_.cranes[crane]; }
  const CraneStats& stats(int crane) const { return state_.stats[crane]; }
  double max_joint_error_m() const { return state_.max_joint_error_m; }
  bool stopped() const { return state_.stopped; }
  const std::string& stop_reason() const { return state_.stop_reason; }
  const Suspension& suspension() const { return *suspension_; }
  double load_tilt_rad() const { return suspension_->load_tilt_rad(); }
  double load_weight_n() const { return scenario_.load.mass_kg * scenario_.sim.gravity_m_s2; }
  Eigen::Vector3d load_cog_world_m() const { return suspension_->Position_m(suspension_->load()); }
  // Lowest point of the load's cylinder above the ground, m.
  double load_clearance_m() const;
  double load_speed_m_s() const;
  // Share of the load's weight carried by supports rather than slings, 0..1.
  double load_supported_fraction() const;
  // Crane `crane`'s sling tensions on the load over its weight (magnitudes: a sideways pull
  // holds the load too; 0 when none is tied; NaN if the solver diverged).
  double SlingShareOfLoad(int crane) const;
  // World position of the load's bottom (tail) end centre.
  Eigen::Vector3d load_bottom_center_world_m() const;
  // Horizontal distance from the load's bottom centre to the foundation's top centre, m.
  double set_down_error_m() const;
  const std::vector<CollisionEvent>& events() const { return suspension_->contacts().events(); }
  int64_t clash_count() const { return suspension_->contacts().clash_count(); }
  // Least distances of the load, hooks, ropes and booms to the steel and the other crane at the
  // last measurement (every scenario clearance.period_s; clearance.h), and each part's least over
  // the measurements of the run.
  const ClearanceMonitor& clearance() const { return *clearance_; }
  const std::vector<ClearanceRecord>& clearance_least() const { return state_.clearance_least; }
  std::vector<std::string> crane_names() const;

  SimState Save() const;
  void Restore(const SimState& state);
  // FNV-1a 64-bit over the time, joints, rigging topology, the LMI's memory and every body's
  // exact state.
  uint64_t StateHash() const;
  static std::string HashHex(uint64_t hash);

 private:
  // Readings of every crane from the present state. push_hook_load: add this step's rope tension
  // to the LMI's window (once per Step); false re-reads a state without advancing the filter
  // (construction, Restore).
  void CheckEnergy(double energy_before_j);
  // Crane `crane`'s boom for joints q at time_s, tilted by any ground settlement then.
  crane::BoomPose PoseAt(int crane, const std::array<double, crane::kAxisCount>& q, double time_s) const;
  // The rotation of crane `crane`'s ground settlements at time_s; false (identity) if none.
  bool SettlementRotation(int crane, double time_s, Eigen::Matrix3d* r) const;
  // A world point in the crane's untilted frame (about its slew axis at ground level).
  Eigen::Vector3d UntiltedPoint(int crane, const Eigen::Vector3d& world_m, double time_s) const;
  Eigen::Vector3d WindAt(double time_s) const;
  // Hoist brake slip: pays out crane i's rope while its hoist stick is idle.
  void ApplyBrakeSlip(int crane, double rope_before_m, double dt_s);
  // The slew brake fault: the slew turns under the line's side pull (faults.h).
  void ApplySlewDrift(int crane, double slew_before_rad, double dt_s);
  bool FaultActive(FaultKind kind, int crane) const;
  void UpdateReadings(bool push_hook_load);
  void UpdateStats();
  // Measures the clearances of the present state; record: fold them into the run's least.
  void UpdateClearances(bool record);

  const Scenario& scenario_;
  std::vector<crane::AxisController> controllers_;
  std::vector<crane::LoadChart> charts_;
  std::unique_ptr<Suspension> suspension_;
  std::unique_ptr<ClearanceMonitor> clearance_;
  std::vector<Segment> boom_lines_;  // per crane, foot pin -> tip, for the clearances
  int64_t clearance_every_ = 1;      // steps between clearance measurements
  SimState state_;
  std::vector<CraneReadings> readings_;
  std::vector<uint8_t> blocking_before_;  // per crane, the LMI state before this step's readings
};

// Fills the scenario's initial joints that are NaN ("auto"): slew and luff put the boom tip
// above the midpoint of the crane's lugs, the rope length makes the slings exactly their rigged
// length with the hook plumb. Throws std::invalid_argument if a crane cannot reach.
void ResolveInitialJoints(Scenario* scenario);

}  // namespace rig::physics
