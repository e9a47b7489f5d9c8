#include "physics/plan_world.h"

#include "physics/simulation.h"

namespace rig::physics {

double SimulationPlanWorld::time_s() const { return sim_->time_s(); }
int SimulationPlanWorld::crane_count() const { return sim_->crane_count(); }
int SimulationPlanWorld::CraneIndex(const std::string& name) const { return sim_->CraneIndex(name); }
const crane::AxisLimits& SimulationPlanWorld::axis_limits(int crane, int axis) const {
  return sim_->scenario().cranes[crane].crane.axes[axis];
}
double SimulationPlanWorld::heading_rad(int crane) const {
  return sim_->scenario().cranes[crane].crane.geometry.theta1_rad;
}
crane::JointState SimulationPlanWorld::joints(int crane) const { return sim_->control(crane).joints; }
Eigen::Vector3d SimulationPlanWorld::hook_world_m(int crane) const { return sim_->readings(crane).hook_world_m; }
Eigen::Vector3d SimulationPlanWorld::boom_tip_world_m(int crane) const {
  return sim_->readings(crane).boom.tip_world_m;
}
double SimulationPlanWorld::load_tilt_rad() const { return sim_->load_tilt_rad(); }
double SimulationPlanWorld::load_clearance_m() const { return sim_->load_clearance_m(); }
double SimulationPlanWorld::load_speed_m_s() const { return sim_->load_speed_m_s(); }
double SimulationPlanWorld::load_supported_fraction() const { return sim_->load_supported_fraction(); }
double SimulationPlanWorld::sling_pull_n(int crane) const {
  double sum = 0.0;
  const int slings = static_cast<int>(sim_->scenario().cranes[crane].rigging.lugs.size());
  for (int s = 0; s < slings; ++s) sum += sim_->suspension().SlingTension_n(crane, s);
  return sum;
}
void SimulationPlanWorld::SetCommand(int crane, const crane::OperatorCommand& command) {
  sim_->SetCommand(crane, command);
}
bool SimulationPlanWorld::Tie(int crane) { return sim_->Tie(crane); }
bool SimulationPlanWorld::Release(int crane) { return sim_->Release(crane); }
void SimulationPlanWorld::EStop(int crane, bool pressed) { sim_->SetEStop(crane, pressed); }

}  // namespace rig::physics
