#include "console/console_plan_world.h"

#include <stdexcept>

namespace rig::console {
namespace {

Eigen::Vector3d Vector(const double v[3]) { return Eigen::Vector3d(v[0], v[1], v[2]); }

}  // namespace

ConsolePlanWorld::ConsolePlanWorld(const physics::Scenario& scenario, int own_crane)
    : scenario_(scenario), own_crane_(own_crane) {
  if (own_crane < 0 || own_crane >= static_cast<int>(scenario.cranes.size())) {
    throw std::invalid_argument("ConsolePlanWorld: crane index " + std::to_string(own_crane) + " is not in scenario " +
                                scenario.source_file + " (" + std::to_string(scenario.cranes.size()) + " cranes)");
  }
}

void ConsolePlanWorld::SetWorldState(const crane_msgs::lcmt_world_state& world) {
  world_ = world;
  has_world_ = true;
}

const crane_msgs::lcmt_crane_state* ConsolePlanWorld::Crane(int crane) const {
  for (const auto& c : world_.cranes) {
    if (c.crane_index == crane) return &c;
  }
  return nullptr;
}

double ConsolePlanWorld::time_s() const { return static_cast<double>(world_.utime) * 1e-6; }

int ConsolePlanWorld::crane_count() const { return static_cast<int>(scenario_.cranes.size()); }

int ConsolePlanWorld::CraneIndex(const std::string& name) const {
  for (size_t i = 0; i < scenario_.cranes.size(); ++i) {
    if (scenario_.cranes[i].crane.name == name) return static_cast<int>(i);
  }
  return -1;
}

const crane::AxisLimits& ConsolePlanWorld::axis_limits(int crane, int axis) const {
  return scenario_.cranes.at(static_cast<size_t>(crane)).crane.axes.at(static_cast<size_t>(axis));
}

double ConsolePlanWorld::heading_rad(int crane) const {
  const crane_msgs::lcmt_crane_state* c = Crane(crane);
  return c != nullptr ? c->heading_rad : 0.0;
}

crane::JointState ConsolePlanWorld::joints(int crane) const {
  crane::JointState j;
  const crane_msgs::lcmt_crane_state* c = Crane(crane);
  if (c == nullptr) return j;
  j.position = {c->travel_m, c->slew_rad, c->luff_rad, c->rope_length_m};
  j.velocity = {c->travel_rate_m_s, c->slew_rate_rad_s, c->luff_rate_rad_s, c->rope_rate_m_s};
  return j;
}

Eigen::Vector3d ConsolePlanWorld::hook_world_m(int crane) const {
  const crane_msgs::lcmt_crane_state* c = Crane(crane);
  return c != nullptr ? Vector(c->hook_world_m) : Eigen::Vector3d::Zero();
}

Eigen::Vector3d ConsolePlanWorld::boom_tip_world_m(int crane) const {
  const crane_msgs::lcmt_crane_state* c = Crane(crane);
  return c != nullptr ? Vector(c->boom_tip_world_m) : Eigen::Vector3d::Zero();
}

double ConsolePlanWorld::load_tilt_rad() const { return world_.load_tilt_rad; }
double ConsolePlanWorld::load_clearance_m() const { return world_.load_clearance_m; }
double ConsolePlanWorld::load_speed_m_s() const { return world_.load_speed_m_s; }
double ConsolePlanWorld::load_supported_fraction() const { return world_.load_supported_fraction; }
double ConsolePlanWorld::sling_pull_n(int crane) const {
  const crane_msgs::lcmt_crane_state* c = Crane(crane);
  return c != nullptr ? c->sling_tension_n[0] + c->sling_tension_n[1] : 0.0;
}

void ConsolePlanWorld::SetCommand(int crane, const crane::OperatorCommand& command) {
  if (crane == own_crane_) own_command_ = command;
}

bool ConsolePlanWorld::Tie(int crane) {
  if (crane == own_crane_) tie_requested_ = true;
  return true;
}

bool ConsolePlanWorld::Release(int crane) {
  if (crane == own_crane_) release_requested_ = true;
  return true;
}

void ConsolePlanWorld::FillAxes(crane_msgs::lcmt_operator_command* m) const {
  m->travel_forward = static_cast<float>(crane::SanitizeRate(own_command_.travel_forward, nullptr));
  m->slew_left = static_cast<float>(crane::SanitizeRate(own_command_.slew_left, nullptr));
  m->boom_up = static_cast<float>(crane::SanitizeRate(own_command_.boom_up, nullptr));
  m->hoist_up = static_cast<float>(crane::SanitizeRate(own_command_.hoist_up, nullptr));
}

bool ConsolePlanWorld::TakeTieRequest() {
  const bool requested = tie_requested_;
  tie_requested_ = false;
  return requested;
}

void ConsolePlanWorld::EStop(int crane, bool pressed) {
  if (crane != own_crane_) return;
  e_stop_ = pressed;
  reset_requested_ = !pressed;
}

bool ConsolePlanWorld::TakeResetRequest() {
  const bool requested = reset_requested_;
  reset_requested_ = false;
  return requested;
}

bool ConsolePlanWorld::TakeReleaseRequest() {
  const bool requested = release_requested_;
  release_requested_ = false;
  return requested;
}

}  // namespace rig::console
