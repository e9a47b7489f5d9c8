#include "physics/plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rig::physics {
namespace {

constexpr double kArrivedTolerance[crane::kAxisCount] = {2e-3, 2e-4, 2e-4, 2e-3};  // m, rad, rad, m
constexpr double kPlumbGain_1_s = 0.4;      // travel speed per metre of hoist-line offset
constexpr double kPlumbReturnGain_1_s = 0.05;  // travel speed per metre from the travel mark
constexpr double kClearanceGain_1_s = 0.5;  // hoist speed per metre of clearance error
constexpr double kSlackPull_n = 2000.0;       // slings pulling less than this are slack
// Final approach of a goto: axis speed per unit of remaining error. A console sees the crane
// through 60 Hz world states and the network, up to a few tenths of a second of sim time late
// when the rig runs faster than real time; 0.5 1/s keeps that delayed loop well damped (2 1/s
// overshot and set the hanging load swinging).
constexpr double kGotoGain_1_s = 0.5;

// Axis sense -> operator sense factor (travel +, slew +, luff = -boom_up, hoist = -hoist_up).
constexpr double kOperatorSign[crane::kAxisCount] = {1.0, 1.0, -1.0, -1.0};

const char* ActionName(PlanAction a) {
  switch (a) {
    case PlanAction::kNone: return "wait";
    case PlanAction::kTie: return "tie";
    case PlanAction::kRelease: return "release";
    case PlanAction::kDrive: return "drive";
    case PlanAction::kGoto: return "goto";
    case PlanAction::kKeepPlumb: return "keep_plumb";
    case PlanAction::kKeepClearance: return "keep_clearance";
    case PlanAction::kStop: return "stop";
    case PlanAction::kEnd: return "end";
    case PlanAction::kEStop: return "e_stop";
    case PlanAction::kEStopReset: return "e_stop_reset";
  }
  return "?";
}

}  // namespace

PlanRunner::PlanRunner(const Plan& plan, const PlanWorld& world)
    : plan_(plan), drivers_(world.crane_count()) {}

PlanRunner::PlanRunner(const Plan& plan, const Simulation& sim) : plan_(plan), drivers_(sim.crane_count()) {}

bool PlanRunner::Update(Simulation* sim) {
  SimulationPlanWorld world(sim);
  return Update(&world);
}

double DefaultHold_s(PlanCondition condition) { return condition == PlanCondition::kSettled ? 2.0 : 0.0; }

bool PlanRunner::ConditionMet(const PlanStep& step, const PlanWorld& sim) const {
  switch (step.condition) {
    case PlanCondition::kNone:
      return true;
    case PlanCondition::kReached: {
      const int only = step.crane.empty() ? -1 : sim.CraneIndex(step.crane);
      for (int c = 0; c < sim.crane_count(); ++c) {
        if (only >= 0 && c != only) continue;
        for (const AxisBehaviour& a : drivers_[c].axes) {
          if (a.mode == AxisBehaviour::kGoto && !a.arrived) return false;
        }
      }
      return true;
    }
    case PlanCondition::kTiltAbove:
      return sim.load_tilt_rad() * 180.0 / M_PI > step.condition_value;
    case PlanCondition::kSettled:
      return sim.load_speed_m_s() < step.condition_value;
    case PlanCondition::kLoadSupported:
      return sim.load_supported_fraction() > step.condition_value;
  }
  return false;
}

void PlanRunner::Apply(const PlanStep& step, PlanWorld* sim) {
  const int c = step.crane.empty() ? -1 : sim->CraneIndex(step.crane);
  char text[200];
  std::snprintf(text, sizeof text, "t=%.3f s line %d: %s %s", sim->time_s(), step.line,
                step.crane.empty() ? "plan" : step.crane.c_str(), ActionName(step.action));
  log_.push_back(text);
  if (step.action == PlanAction::kEnd) {
    ended_ = true;
    return;
  }
  if (step.action == PlanAction::kNone) return;
  if (c < 0) {
    failure_ = "line " + std::to_string(step.line) + ": unknown crane '" + step.crane + "'";
    return;
  }
  CraneDriver& d = drivers_[c];
  const auto q = sim->joints(c).position;
  switch (step.action) {
    case PlanAction::kTie:
      if (!sim->Tie(c)) {
        failure_ = "line " + std::to_string(step.line) + ": slings of '" + step.crane + "' do not reach their lugs";
      }
      break;
    case PlanAction::kRelease:
      if (!sim->Release(c)) {
        failure_ = "line " + std::to_string(step.line) + ": release of '" + step.crane +
                   "' refused: its slings still carry the load (safety.release_max_load_share)";
      }
      break;
    case PlanAction::kDrive: {
      const double sticks[crane::kAxisCount] = {step.sticks.travel_forward, step.sticks.slew_left,
                                                step.sticks.boom_up, step.sticks.hoist_up};
      for (int a = 0; a < crane::kAxisCount; ++a) {
        d.axes[a] = {AxisBehaviour::kFixed, sticks[a] * kOperatorSign[a], 1.0, step.ramp_s, true};
      }
      break;
    }
    case PlanAction::kGoto:
      d.axes[step.axis] = {AxisBehaviour::kGoto, step.relative ? q[step.axis] + step.target : step.target,
                           step.max_rate, step.ramp_s, false};
      break;
    case PlanAction::kKeepPlumb:
      d.axes[crane::kTravel] = {AxisBehaviour::kPlumb, step.target, step.max_rate, step.ramp_s, true};
      break;
    case PlanAction::kKeepClearance:
      d.axes[crane::kHoist] = {AxisBehaviour::kClearance, step.clearance_m, step.max_rate, step.ramp_s, true};
      break;
    case PlanAction::kStop:
      for (AxisBehaviour& a : d.axes) a = AxisBehaviour{};
      break;
    case PlanAction::kEStop:
    case PlanAction::kEStopReset:
      sim->EStop(c, step.action == PlanAction::kEStop);
      for (AxisBehaviour& a : d.axes) a = AxisBehaviour{};  // hands off the sticks
      break;
    default:
      break;
  }
}

void PlanRunner::Drive(PlanWorld* sim, double dt) {
  for (int c = 0; c < sim->crane_count(); ++c) {
    CraneDriver& d = drivers_[c];
    const crane::JointState joints = sim->joints(c);
    std::array<double, crane::kAxisCount> want{};  // axis sense, fraction of max speed
    for (int a = 0; a < crane::kAxisCount; ++a) {
      AxisBehaviour& b = d.axes[a];
      const crane::AxisLimits& limit = sim->axis_limits(c, a);
      const double vmax = limit.max_speed;
      switch (b.mode) {
        case AxisBehaviour::kIdle:
          break;
        case AxisBehaviour::kFixed:
          want[a] = b.value;
          break;
        case AxisBehaviour::kGoto: {
          const double error = b.value - joints.position[a];
          // Deceleration the trainee can count on: the crane's, or the stick ramp's if slower.
          double decel = limit.max_accel;
          if (b.ramp_s > 0.0) decel = std::min(decel, vmax / b.ramp_s);
          const double v = std::min({b.max_rate * vmax, 0.8 * std::sqrt(2.0 * decel * std::abs(error)),
                                     kGotoGain_1_s * std::abs(error)});
          want[a] = std::copysign(v / vmax, error);
          b.arrived = std::abs(error) < kArrivedTolerance[a] && std::abs(joints.velocity[a]) < 0.05 * vmax;
          if (b.arrived) want[a] = 0.0;
          break;
        }
        case AxisBehaviour::kPlumb: {
          const double heading = sim->heading_rad(c);
          const Eigen::Vector2d along(std::cos(heading), std::sin(heading));
          const double offset = (sim->hook_world_m(c) - sim->boom_tip_world_m(c)).head<2>().dot(along);
          // Following the hook damps its swing (the line's angle is the swing's lag: a first-
          // order follow at gain k gives a damping ratio of k / 2 omega); a slow drift toward a
          // travel mark keeps the crane where the lift was planned from once the swing is gone.
          const double drift = std::isnan(b.value) ? 0.0 : kPlumbReturnGain_1_s * (b.value - joints.position[a]);
          want[a] = std::clamp((kPlumbGain_1_s * offset + drift) / vmax, -b.max_rate, b.max_rate);
          break;
        }
        case AxisBehaviour::kClearance: {
          const double error = sim->load_clearance_m() - b.value;  // + = too high: pay out
          want[a] = std::clamp(kClearanceGain_1_s * error / vmax, -b.max_rate, b.max_rate);
          // Paying out slack slings lowers nothing (the load hangs from the other crane): a
          // trainee stops instead of running the hook down to the ground.
          if (error > 0.0 && sim->sling_pull_n(c) < kSlackPull_n) want[a] = 0.0;
          break;
        }
      }
      // The stick moves from where it is toward the wanted position no faster than the ramp.
      const double step = b.ramp_s > 0.0 ? dt / b.ramp_s : 1.0;
      d.stick[a] += std::clamp(want[a] - d.stick[a], -step, step);
    }
    crane::OperatorCommand cmd;
    cmd.travel_forward = d.stick[crane::kTravel] * kOperatorSign[crane::kTravel];
    cmd.slew_left = d.stick[crane::kSlew] * kOperatorSign[crane::kSlew];
    cmd.boom_up = d.stick[crane::kLuff] * kOperatorSign[crane::kLuff];
    cmd.hoist_up = d.stick[crane::kHoist] * kOperatorSign[crane::kHoist];
    sim->SetCommand(c, cmd);
  }
}

bool PlanRunner::Update(PlanWorld* sim) {
  if (ended_ || failed()) return false;
  if (sim->time_s() >= plan_.end_time_s) {
    ended_ = true;
    return false;
  }
  while (cursor_ < plan_.steps.size()) {
    const PlanStep& step = plan_.steps[cursor_];
    if (sim->time_s() + 1e-9 < step.at_s) break;
    if (wait_started_s_ < 0.0) wait_started_s_ = sim->time_s();
    const bool met = ConditionMet(step, *sim);
    if (!met) holding_since_s_ = -1.0;
    if (met && holding_since_s_ < 0.0) holding_since_s_ = sim->time_s();
    if (!met || sim->time_s() - holding_since_s_ + 1e-9 < step.hold_s) {
      if (sim->time_s() - wait_started_s_ > step.timeout_s) {
        failure_ = "line " + std::to_string(step.line) + ": condition not met within " +
                   std::to_string(step.timeout_s) + " s";
        return false;
      }
      break;
    }
    wait_started_s_ = -1.0;
    holding_since_s_ = -1.0;
    Apply(step, sim);
    ++cursor_;
    if (ended_ || failed()) return false;
  }
  const double dt = last_update_s_ < 0.0 ? 0.0 : std::max(0.0, sim->time_s() - last_update_s_);
  last_update_s_ = sim->time_s();
  Drive(sim, dt);
  return true;
}

}  // namespace rig::physics
