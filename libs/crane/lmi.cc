// Load moment indicator (lmi.h).
#include "crane/lmi.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "crane/kinematics.h"

namespace rig::crane {
namespace {

// Probe steps for "does this motion raise the load moment": small enough that the answer is the
// sign of the first derivative, large enough that the moment change (~1e-5 relative for a rope
// a few degrees off plumb) is far above rounding (~1e-15 relative).
constexpr double kTravelProbe_m = 1e-4;
constexpr double kSlewProbe_rad = 1e-5;
// Relative change of the moment (per probe step) treated as "unchanged".
constexpr double kMomentRelativeEpsilon = 1e-9;

// Blocks the direction(s) of `axis` whose first-order effect raises the moment.
//
// Central difference: the derivative is (M(+h) - M(-h)) / 2h, which cancels the even
// (second-order) part. Rejected: two one-sided differences M(+-h) - M(0) with an epsilon. With a
// plumb rope a slew raises the moment in both directions to second order (the rope tilts either
// way), so one-sided tests need an epsilon tuned to h, rope length and radius to leave both
// directions open, and the same epsilon then hides small first-order side pulls.
uint32_t RaisingDirections(const CraneGeometry& geometry,
                           const std::array<double, kAxisCount>& joints, int axis, double probe,
                           double hook_load_n, const Eigen::Vector3d& hook_world_m,
                           double moment_n_m) {
  std::array<double, kAxisCount> plus = joints;
  std::array<double, kAxisCount> minus = joints;
  plus[axis] += probe;
  minus[axis] -= probe;
  const double half_difference = 0.5 * (LoadMoment(geometry, plus, hook_load_n, hook_world_m) -
                                        LoadMoment(geometry, minus, hook_load_n, hook_world_m));
  const double epsilon = kMomentRelativeEpsilon * std::abs(moment_n_m);
  uint32_t mask = 0;
  if (half_difference > epsilon) mask |= BlockBit(axis, +1);
  if (half_difference < -epsilon) mask |= BlockBit(axis, -1);
  return mask;
}

}  // namespace

double LoadMoment(const CraneGeometry& geometry, const std::array<double, kAxisCount>& joints,
                  double hook_load_n, const Eigen::Vector3d& hook_world_m) {
  const BoomPose pose = ComputeBoomPose(geometry, joints);
  const Eigen::Vector3d arm = pose.tip_world_m - pose.slew_axis_world_m;
  Eigen::Vector3d rope = hook_world_m - pose.tip_world_m;
  const double rope_length_m = rope.norm();
  // Hook at the sheave (zero rope): the direction is undefined; take the plumb line.
  const Eigen::Vector3d direction =
      rope_length_m > 1e-9 ? Eigen::Vector3d(rope / rope_length_m) : Eigen::Vector3d(0, 0, -1);
  const Eigen::Vector3d moment = arm.cross(hook_load_n * direction);
  return std::hypot(moment.x(), moment.y());
}

const char* ChartRangeName(ChartRange range) {
  switch (range) {
    case ChartRange::kRated:
      return "rated";
    case ChartRange::kBelowFirstRadius:
      return "below the first chart radius";
    case ChartRange::kBeyondLastRadius:
      return "beyond the last chart radius";
  }
  return "?";
}

LmiMemory MakeLmiMemory(const CraneParams& params, double dt_s) {
  LmiMemory memory;
  const double samples = dt_s > 0.0 ? std::round(params.lmi_filter_window_s / dt_s) : 1.0;
  memory.window.samples_n.assign(static_cast<size_t>(std::clamp(samples, 1.0, 1e7)), 0.0);
  return memory;
}

// A moving average rather than a first-order low-pass, for three reasons:
// - It is the quasi-static load in the momentum sense: for a hanging load the mean rope tension
//   over a window is the weight plus (change of its vertical momentum over the window) / window. A
//   snatch or a bounce that starts and ends with the load at the same speed therefore drops out
//   of the reading once it lies inside the window; one that is still going on counts with its
//   area only: a pulse d s long, e % over the load, raises the reading by e d / W.
// - Its memory is finite: a sustained overload of any size is blocked at the latest W after it
//   began, whatever the reading was before; a first-order filter needs tau ln(excess before /
//   excess now) for that, without bound as the overload gets marginal (4.6 tau for 101 % from 0).
// - At the same lag behind a slow ramp (W / 2 for the window, tau for the low-pass) it passes
//   less of a short pulse: a 1 s pulse counts 1 / W = 50 % with W = 2 s but 1 - exp(-1 / tau) =
//   63 % with tau = 1 s (and 86 % with tau = 0.5 s, which blocks a 1 s snatch to 115 % from any
//   load above 4 % of the chart).
// The price is memory: N samples per crane in the state (2000 doubles at 1 ms) instead of one.
// The running sum is recomputed from the samples each time the ring wraps, so rounding cannot
// accumulate over a long session (and the result stays a pure function of the state).
void PushHookLoad(double hook_load_n, HookLoadWindow* window) {
  const size_t n = window->samples_n.size();
  if (n == 0 || !std::isfinite(hook_load_n)) return;
  if (!window->primed) {
    std::fill(window->samples_n.begin(), window->samples_n.end(), hook_load_n);
    window->sum_n = hook_load_n * static_cast<double>(n);
    window->next = 0;
    window->primed = true;
    return;
  }
  window->sum_n += hook_load_n - window->samples_n[window->next];
  window->samples_n[window->next] = hook_load_n;
  if (++window->next >= n) {
    window->next = 0;
    window->sum_n = std::accumulate(window->samples_n.begin(), window->samples_n.end(), 0.0);
  }
}

double FilteredHookLoad(const HookLoadWindow& window) {
  if (!window.primed || window.samples_n.empty()) return 0.0;
  return window.sum_n / static_cast<double>(window.samples_n.size());
}

LmiReading EvaluateLmi(const CraneParams& params, const LoadChart& chart, const std::array<double, kAxisCount>& joints,
                       double hook_load_n, const Eigen::Vector3d& hook_world_m, double gravity_m_s2,
                       bool enforce_tandem, LmiMemory* memory) {
  const BoomPose pose = ComputeBoomPose(params.geometry, joints);
  LmiReading reading;
  reading.working_radius_m = pose.working_radius_m;
  // Not rated outside the chart's radius range, at either end. LoadChart::CapacityKg answers the
  // first point's capacity below the first radius; that is a made-up rating for a boom steeper
  // than any the chart covers, so the LMI does not ask it there.
  const double radius_m = pose.working_radius_m;
  if (radius_m >= chart.min_radius_m() && radius_m <= chart.max_radius_m()) {
    reading.chart_range = ChartRange::kRated;
  } else if (radius_m < chart.min_radius_m()) {
    reading.chart_range = ChartRange::kBelowFirstRadius;
  } else {
    reading.chart_range = ChartRange::kBeyondLastRadius;  // also NaN
  }
  reading.rated = reading.chart_range == ChartRange::kRated;
  reading.rated_capacity_n = reading.rated ? chart.CapacityKg(radius_m) * gravity_m_s2 : 0.0;
  reading.hook_load_n = hook_load_n;
  reading.filtered_hook_load_n = FilteredHookLoad(memory->window);
  const double load_n = reading.filtered_hook_load_n;

  const bool inputs_finite = std::isfinite(hook_load_n) && std::isfinite(load_n) && hook_world_m.allFinite();
  const bool judged = inputs_finite && reading.rated && reading.rated_capacity_n > 0.0;
  if (judged) {
    reading.capacity_pct = 100.0 * hook_load_n / reading.rated_capacity_n;
    reading.filtered_capacity_pct = 100.0 * load_n / reading.rated_capacity_n;
  } else {
    reading.capacity_pct = 1e9;  // not rated here, or a load we cannot read: fail safe
    reading.filtered_capacity_pct = 1e9;
  }
  reading.tandem_ok = judged && params.tandem_factor * load_n <= reading.rated_capacity_n;
  reading.load_moment_n_m = inputs_finite ? LoadMoment(params.geometry, joints, load_n, hook_world_m) : 0.0;

  // Latches with hysteresis. Each is set and cleared by the present reading only (no counters),
  // so that re-evaluating a restored state changes nothing.
  const double pct = reading.filtered_capacity_pct;
  if (!judged || pct >= 100.0 * params.lmi_block_fraction) {
    memory->overload_latched = true;
  } else if (pct < 100.0 * params.lmi_release_fraction) {
    memory->overload_latched = false;
  }
  const double tandem_pct = judged ? params.tandem_factor * pct : 1e9;
  const double tandem_release_pct = 100.0 * params.lmi_release_fraction / params.lmi_block_fraction;
  if (!enforce_tandem || tandem_pct < tandem_release_pct) {
    memory->tandem_latched = false;  // not enforced (one crane let go) clears it at once
  } else if (tandem_pct > 100.0) {
    memory->tandem_latched = true;
  }
  if (!judged || pct >= 100.0 * params.lmi_warn_fraction) {
    memory->warning_latched = true;
  } else if (pct < 100.0 * params.lmi_warn_release_fraction) {
    memory->warning_latched = false;
  }

  if (memory->overload_latched) {
    reading.state = LmiState::kBlocking;
  } else if (memory->tandem_latched) {
    reading.state = LmiState::kBlocking;
    reading.tandem_blocking = true;
  } else if (memory->warning_latched) {
    reading.state = LmiState::kWarning;
  }
  if (reading.state != LmiState::kBlocking) return reading;

  // Hoist up (shorter rope) and boom down (theta3 grows) always raise the moment.
  reading.blocked_mask = BlockBit(kHoist, -1) | BlockBit(kLuff, +1);
  if (!inputs_finite) {
    // Cannot tell which way the rope pulls: stop travel and slew both ways.
    reading.blocked_mask |=
        BlockBit(kTravel, +1) | BlockBit(kTravel, -1) | BlockBit(kSlew, +1) | BlockBit(kSlew, -1);
    return reading;
  }
  reading.blocked_mask |= RaisingDirections(params.geometry, joints, kTravel, kTravelProbe_m, load_n, hook_world_m,
                                            reading.load_moment_n_m);
  reading.blocked_mask |=
      RaisingDirections(params.geometry, joints, kSlew, kSlewProbe_rad, load_n, hook_world_m, reading.load_moment_n_m);
  // A boom steeper than the chart (below its first radius) has one way back into it: boom down.
  // It stays open while the load is within the first radius's rating, which is the highest the
  // boom meets on the way out; above that rating boom down would overload it and stays blocked.
  if (reading.chart_range == ChartRange::kBelowFirstRadius &&
      load_n <= chart.points().front().capacity_kg * gravity_m_s2 * params.lmi_block_fraction) {
    reading.blocked_mask &= ~BlockBit(kLuff, +1);
  }
  return reading;
}

LmiReading EvaluateLmi(const CraneParams& params, const LoadChart& chart, const std::array<double, kAxisCount>& joints,
                       double hook_load_n, const Eigen::Vector3d& hook_world_m, double gravity_m_s2,
                       bool enforce_tandem) {
  LmiMemory memory;
  memory.window.samples_n.assign(1, 0.0);
  memory.window.primed = true;
  memory.window.samples_n[0] = hook_load_n;
  memory.window.sum_n = hook_load_n;
  return EvaluateLmi(params, chart, joints, hook_load_n, hook_world_m, gravity_m_s2, enforce_tandem, &memory);
}

}  // namespace rig::crane
