// Hand-built messages and scenarios for the operator-console tests.
#pragma once

#include <string>

#include "crane_msgs/lcmt_world_state.hpp"
#include "physics/scenario.h"

namespace rig::console::testing {

// A crane state with every figure distinct, so that a mixed-up field shows.
inline crane_msgs::lcmt_crane_state CraneState(int index, const std::string& name) {
  crane_msgs::lcmt_crane_state c{};
  const double k = index + 1.0;
  c.utime = 12500000;
  c.name = name;
  c.crane_index = static_cast<int8_t>(index);
  c.travel_m = 1.5 * k;
  c.slew_rad = 0.25 * k;
  c.luff_rad = 0.5 + 0.1 * k;
  c.rope_length_m = 20.0 + k;
  c.travel_rate_m_s = 0.01 * k;
  c.slew_rate_rad_s = 0.002 * k;
  c.luff_rate_rad_s = -0.003 * k;
  c.rope_rate_m_s = 0.04 * k;
  c.base_world_m[0] = 10.0 * k;
  c.heading_rad = 0.3 * k;
  c.boom_tip_world_m[0] = 5.0 * k;
  c.boom_tip_world_m[1] = 6.0 * k;
  c.boom_tip_world_m[2] = 50.0 + k;
  c.boom_angle_rad = 1.0;
  c.working_radius_m = 18.0 + k;
  c.hook_world_m[0] = 5.5 * k;
  c.hook_world_m[1] = 6.5 * k;
  c.hook_world_m[2] = 30.0 + k;
  c.cable_angle_rad = 0.01 * k;
  c.hook_load_n = 9.80665e5 * k;  // 100 t per k
  c.rated_capacity_n = 2.0 * 9.80665e5;
  c.capacity_pct = 100.0 * c.hook_load_n / c.rated_capacity_n;
  c.dynamic_capacity_pct = c.capacity_pct;
  c.lmi_rated = 1;
  c.lmi_state = c.capacity_pct >= 100.0 ? 2 : c.capacity_pct >= 90.0 ? 1 : 0;
  c.tandem_ok = 1;
  c.control_state = 0;
  return c;
}

inline crane_msgs::lcmt_world_state WorldState(double time_s) {
  crane_msgs::lcmt_world_state w{};
  w.utime = static_cast<int64_t>(time_s * 1e6);
  w.step = static_cast<int64_t>(time_s * 1000);
  w.real_time_factor = 1.0;
  w.num_cranes = 2;
  w.cranes = {CraneState(0, "main"), CraneState(1, "tail")};
  w.load_tilt_rad = 0.7;
  w.load_cog_world_m[2] = 4.0;
  w.load_speed_m_s = 0.12;
  w.load_clearance_m = 1.25;
  w.load_supported_fraction = 0.35;
  return w;
}

// Two cranes, "main" and "tail", with distinct axis limits; no steel, no load details.
inline physics::Scenario TwoCraneScenario() {
  physics::Scenario s;
  s.source_file = "test-scenario";
  for (int c = 0; c < 2; ++c) {
    physics::CraneSetup setup;
    setup.crane.name = c == 0 ? "main" : "tail";
    for (int a = 0; a < crane::kAxisCount; ++a) {
      setup.crane.axes[a] = {-100.0 - a, 100.0 + a + 10 * c, 0.5 + 0.1 * a + c, 0.2 + 0.01 * a};
    }
    s.cranes.push_back(setup);
  }
  return s;
}

}  // namespace rig::console::testing
