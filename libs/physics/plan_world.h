// What a scripted trainee can see and do: the erection information a console shows and the
// controls it has. PlanRunner works on this interface so the same plan drives the simulation
// directly (headless physics-proc, tests) or through LCM from an operator console.
#pragma once

#include <Eigen/Dense>
#include <string>

#include "crane/axis_control.h"
#include "crane/crane_params.h"

namespace rig::physics {

class Simulation;

class PlanWorld {
 public:
  virtual ~PlanWorld() = default;

  virtual double time_s() const = 0;                       // simulation time
  virtual int crane_count() const = 0;
  virtual int CraneIndex(const std::string& name) const = 0;  // -1 if unknown
  virtual const crane::AxisLimits& axis_limits(int crane, int axis) const = 0;
  virtual double heading_rad(int crane) const = 0;          // track heading theta1
  virtual crane::JointState joints(int crane) const = 0;
  virtual Eigen::Vector3d hook_world_m(int crane) const = 0;
  virtual Eigen::Vector3d boom_tip_world_m(int crane) const = 0;
  virtual double load_tilt_rad() const = 0;
  virtual double load_clearance_m() const = 0;
  virtual double load_speed_m_s() const = 0;
  virtual double load_supported_fraction() const = 0;       // weight on supports, 0..1
  virtual double sling_pull_n(int crane) const = 0;         // sum of the crane's sling tensions

  // Controls. A world may accept them only for the cranes it drives (an operator console drives
  // one); Tie returns false if the slings do not reach.
  virtual void SetCommand(int crane, const crane::OperatorCommand& command) = 0;
  virtual bool Tie(int crane) = 0;
  // False if the release was refused (its slings still carry the load).
  virtual bool Release(int crane) = 0;
  // Presses (true) or resets (false) the crane's e-stop.
  virtual void EStop(int crane, bool pressed) = 0;
};

// The simulation itself, every crane driven.
class SimulationPlanWorld : public PlanWorld {
 public:
  explicit SimulationPlanWorld(Simulation* sim) : sim_(sim) {}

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
  bool Release(int crane) override;
  void EStop(int crane, bool pressed) override;

 private:
  Simulation* sim_;
};

}  // namespace rig::physics
