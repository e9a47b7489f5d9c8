// Crane model parameters (constant once loaded) and joint state (mutable).
//
// Axes, in axis sense (the sign convention of the joint value itself):
//   travel  m    distance along the track heading theta1 from the scenario's start position
//   slew    rad  theta2, cabin slew about the vertical axis, + = counter-clockwise from above
//   luff    rad  theta3, boom from vertical: 0 = vertical, grows as the boom leans out
//   hoist   m    rope length paid out between boom tip and hook block
// The operator's sense (boom_up, hoist_up) is mapped to axis sense in axis_control.h.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rig::crane {

enum Axis : int { kTravel = 0, kSlew = 1, kLuff = 2, kHoist = 3 };
constexpr int kAxisCount = 4;

// "travel", "slew", "luff", "hoist"; "?" for anything else.
const char* AxisName(int axis);

// Bit of a blocked direction in a blocked-direction mask: bit (2 * axis + (direction > 0 ? 0 : 1)),
// directions in axis sense.
constexpr uint32_t BlockBit(int axis, int direction) {
  return 1u << (2 * axis + (direction > 0 ? 0 : 1));
}

struct AxisLimits {
  double min = 0.0;        // axis units (m or rad)
  double max = 0.0;        // axis units
  double max_speed = 0.0;  // axis units per s, > 0
  double max_accel = 0.0;  // axis units per s^2, > 0
};

// Manipulation-model geometry: the DH table of ../shared/paper/NOTES.md.
struct CraneGeometry {
  double x0_m = 0.0;           // slew axis at ground, world x, at travel = 0
  double y0_m = 0.0;           // world y
  double z0_m = 0.0;           // world z of the track frame (ground level)
  double theta1_rad = 0.0;     // track heading in the world frame; travel moves along it
  double d1_m = 3.0;           // slew ring height above the track frame
  double a2_m = 1.5;           // boom foot offset from the slew axis
  double d3_m = 0.0;           // lateral boom offset
  double d4_m = 60.0;          // boom length, foot pin to tip sheave
  double track_length_m = 10.0;  // crawler length, for drawing and collision
  double track_gauge_m = 8.0;    // crawler centre-to-centre width
};

struct LoadChartPoint {
  double radius_m = 0.0;     // working radius from the slew axis
  double capacity_kg = 0.0;  // gross rated capacity (hook block and rigging included)
};

struct CraneParams {
  std::string name = "crane";
  CraneGeometry geometry;
  std::array<AxisLimits, kAxisCount> axes{};  // indexed by Axis
  double hook_block_mass_kg = 2000.0;
  double rope_mass_kg_per_m = 20.0;  // all falls of the hoist line together
  std::vector<LoadChartPoint> load_chart;  // strictly increasing radius_m
  // Load moment indicator (lmi.h), judged on the filtered hook load. Each threshold has its own
  // release below it (hysteresis), so that the unloading of the rope while the hoist brakes
  // (about a / g) cannot clear the state it caused.
  double lmi_warn_fraction = 0.9;           // warn at 90 % of the chart
  double lmi_warn_release_fraction = 0.87;  // the warning clears below 87 %
  double lmi_block_fraction = 1.0;          // block load-moment-raising motions at 100 %
  double lmi_release_fraction = 0.97;       // and allow them again only below 97 %
  double lmi_filter_window_s = 2.0;         // moving-average window of the hook-load reading, s
  double tandem_factor = 1.2;        // tandem lift: factor * hook load must stay within chart
};

// Joint values and rates, indexed by Axis, in axis sense.
struct JointState {
  std::array<double, kAxisCount> position{};  // m or rad
  std::array<double, kAxisCount> velocity{};  // m/s or rad/s
};

}  // namespace rig::crane
