// The scripted trainee's view of the site from an operator console: a physics::PlanWorld that
// answers every query from the latest lcmt_world_state and turns the plan's controls for the
// console's own crane into the fields of the next lcmt_operator_command.
//
//   time_s                  world state utime / 1e6 (simulation time)
//   crane_count, CraneIndex, axis_limits   from the scenario file (constant)
//   joints                  crane_state travel_m, slew_rad, luff_rad, rope_length_m and rates
//   heading_rad, hook_world_m, boom_tip_world_m   from the crane state
//   load_*                  from the world state
// Cranes are found in the world state by their crane_index field, not their position; a crane
// missing from it reads as zeros (and so does everything before the first SetWorldState).
//
// Controls act only for the own crane: SetCommand stores the sticks, Tie and Release raise a
// request that the console sends as a 0.5 s rigging_tie / rigging_release pulse. The partner
// crane's controls are ignored (its own console drives it), and Tie returns true for every crane:
// whether the slings reach is physics' decision, and the plan's later conditions see the result.
// The plan runner still evaluates the partner's behaviours, so conditions such as `reached` on
// the partner crane follow the shared world state.
#pragma once

#include <string>

#include "crane/axis_control.h"
#include "crane_msgs/lcmt_operator_command.hpp"
#include "crane_msgs/lcmt_world_state.hpp"
#include "physics/plan_world.h"
#include "physics/scenario.h"

namespace rig::console {

class ConsolePlanWorld : public physics::PlanWorld {
 public:
  // Borrows `scenario`, which must outlive this object. own_crane: 0 main, 1 tail.
  ConsolePlanWorld(const physics::Scenario& scenario, int own_crane);

  // Copies the state the next queries answer from.
  void SetWorldState(const crane_msgs::lcmt_world_state& world);
  bool has_world_state() const { return has_world_; }

  double time_s() const override;
  int crane_count() const override;
  int CraneIndex(const std::string& name) const override;
  const crane::AxisLimits& axis_limits(int crane, int axis) const override;
  double heading_rad(int crane) const override;
  crane::JointState joints(int crane) const override;
  Eigen::Vector3d hook_world_m(int crane) const override;
  Eigen::Vector3d boom_tip_world_m(int crane) const override;
  double load_tilt_rad() const override;
  double load_clearance_m() const override;
  double load_speed_m_s() const override;
  double load_supported_fraction() const override;
  double sling_pull_n(int crane) const override;
  void SetCommand(int crane, const crane::OperatorCommand& command) override;
  bool Tie(int crane) override;
  bool Release(int crane) override;  // a request: physics decides (true)
  // The own crane's e-stop at this console: pressed latches it, reset asks physics to reset.
  void EStop(int crane, bool pressed) override;
  bool e_stop() const { return e_stop_; }
  bool TakeResetRequest();

  int own_crane() const { return own_crane_; }
  // The last sticks the plan set for the own crane (operator sense, not sanitised).
  const crane::OperatorCommand& own_command() const { return own_command_; }
  // Writes the own crane's sticks into the four axis fields of `message` (sanitised: NaN -> 0,
  // clamped to -1..1); leaves every other field alone.
  void FillAxes(crane_msgs::lcmt_operator_command* message) const;
  // True once per Tie / Release of the own crane since the last call.
  bool TakeTieRequest();
  bool TakeReleaseRequest();

 private:
  const crane_msgs::lcmt_crane_state* Crane(int crane) const;

  const physics::Scenario& scenario_;
  int own_crane_;
  crane_msgs::lcmt_world_state world_{};
  bool has_world_ = false;
  crane::OperatorCommand own_command_;
  bool tie_requested_ = false;
  bool release_requested_ = false;
  bool e_stop_ = false;
  bool reset_requested_ = false;
};

}  // namespace rig::console
