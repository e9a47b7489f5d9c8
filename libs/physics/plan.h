// A plan: the scripted trainee. Timed and conditional operator actions for each crane plus
// rigging events, executed in order. The runner turns the active behaviours into stick
// commands every step, the way a trainee would move the levers.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "crane/axis_control.h"
#include "physics/plan_world.h"
#include "physics/simulation.h"

namespace rig::physics {

enum class PlanAction {
  kNone,           // only wait (for at_s and / or the condition)
  kTie,            // tie the crane's slings to its lugs
  kRelease,        // let go of the crane's rigging
  kDrive,          // hold stick positions (operator sense) until changed
  kGoto,           // drive one axis to a target, decelerating so it stops on it
  kKeepPlumb,      // travel so the hoist line stays vertical along the track
  kKeepClearance,  // hoist so the load's lowest point stays clearance_m above the ground
  kStop,           // all sticks to neutral, behaviours cleared
  kEStop,          // press the crane's e-stop (a drill: an operator reacting, or a test)
  kEStopReset,     // the deliberate e-stop reset
  kEnd,            // end of the plan
};

enum class PlanCondition {
  kNone,
  kReached,         // every goto of the step's crane (all cranes if none) has arrived
  kTiltAbove,       // load tilt above value (deg)
  kSettled,         // load centre of mass speed below value (m/s)
  kLoadSupported,   // fraction of the load's weight carried by supports, not slings, above value
};

struct PlanStep {
  int line = 0;                  // line in the plan file, for messages
  double at_s = 0.0;             // not before this simulation time
  std::string crane;             // crane name; empty for a plan-wide wait or end
  PlanAction action = PlanAction::kNone;
  crane::OperatorCommand sticks; // kDrive
  int axis = 0;                  // kGoto: crane::Axis
  double target = 0.0;           // kGoto: axis units (m or rad), absolute or relative;
                                 // kKeepPlumb: travel position to drift back to (m), NaN: none
  bool relative = false;         // kGoto: target is a change from where the axis is now
  double max_rate = 1.0;         // kGoto, kKeepPlumb, kKeepClearance: stick limit 0..1
  double ramp_s = 0.0;           // stick moved from neutral to full over this time
  double clearance_m = 1.0;      // kKeepClearance
  PlanCondition condition = PlanCondition::kNone;
  double condition_value = 0.0;
  double timeout_s = 600.0;      // condition not met within this time: the plan fails
  // The condition must hold without a break this long before the step is taken. A swinging load
  // passes through zero speed twice a period, so "settled" means settled for a while. A plan
  // file that does not name hold_s gets DefaultHold_s (2 s for kSettled: a turning point of a
  // 10 s swing stays below 0.03 m/s for a fraction of a second, 0 for the others); a step built
  // in code gets what it sets.
  double hold_s = 0.0;
};

// hold_s of a step whose file does not name it.
double DefaultHold_s(PlanCondition condition);

struct Plan {
  std::string name = "plan";
  std::string source_file;
  double end_time_s = 1800.0;    // hard stop
  std::vector<PlanStep> steps;
};

class PlanRunner {
 public:
  PlanRunner(const Plan& plan, const PlanWorld& world);
  // Convenience for the simulation itself (wraps it in a SimulationPlanWorld).
  PlanRunner(const Plan& plan, const Simulation& sim);

  // Call once per control period (every physics step, or every console frame): applies due
  // steps and sets every crane's command. The stick ramps use the time since the last call.
  // Returns false when the plan has ended (kEnd, or end_time_s) or failed.
  bool Update(PlanWorld* world);
  bool Update(Simulation* sim);

  bool failed() const { return !failure_.empty(); }
  const std::string& failure() const { return failure_; }
  size_t next_step() const { return cursor_; }
  // Human-readable log of executed steps ("t=12.300 s line 14: main goto hoist").
  const std::vector<std::string>& log() const { return log_; }

 private:
  struct AxisBehaviour {
    enum Mode { kIdle, kFixed, kGoto, kPlumb, kClearance } mode = kIdle;
    double value = 0.0;      // kFixed: stick (operator sense); kGoto: target; kClearance: height;
                             // kPlumb: travel to drift back to (NaN: none)
    double max_rate = 1.0;
    double ramp_s = 0.0;
    bool arrived = true;
  };
  struct CraneDriver {
    std::array<AxisBehaviour, crane::kAxisCount> axes;
    std::array<double, crane::kAxisCount> stick{};  // current stick, axis sense
  };

  bool ConditionMet(const PlanStep& step, const PlanWorld& world) const;
  void Apply(const PlanStep& step, PlanWorld* world);
  void Drive(PlanWorld* world, double dt_s);

  const Plan& plan_;
  std::vector<CraneDriver> drivers_;
  size_t cursor_ = 0;
  double wait_started_s_ = -1.0;
  double holding_since_s_ = -1.0;  // the waiting step's condition has held since (-1: not now)
  double last_update_s_ = -1.0;
  bool ended_ = false;
  std::string failure_;
  std::vector<std::string> log_;
};

}  // namespace rig::physics
