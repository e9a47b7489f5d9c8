// Load moment indicator (lmi.h).
#include "crane/lmi.h"

#include <cmath>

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

LmiReading EvaluateLmi(const CraneParams& params, const LoadChart& chart,
                       const std::array<double, kAxisCount>& joints, double hook_load_n,
                       const Eigen::Vector3d& hook_world_m, double gravity_m_s2, bool enforce_tandem) {
  const BoomPose pose = ComputeBoomPose(params.geometry, joints);
  LmiReading reading;
  reading.rated_capacity_n = chart.CapacityKg(pose.working_radius_m) * gravity_m_s2;
  const bool inputs_finite = std::isfinite(hook_load_n) && hook_world_m.allFinite();
  if (!inputs_finite || !(reading.rated_capacity_n > 0.0)) {
    reading.capacity_pct = 1e9;  // not rated here, or a load we cannot read: fail safe
  } else {
    reading.capacity_pct = 100.0 * hook_load_n / reading.rated_capacity_n;
  }
  reading.tandem_ok =
      inputs_finite && params.tandem_factor * hook_load_n <= reading.rated_capacity_n;
  reading.load_moment_n_m =
      inputs_finite ? LoadMoment(params.geometry, joints, hook_load_n, hook_world_m) : 0.0;

  if (reading.capacity_pct >= 100.0 * params.lmi_block_fraction) {
    reading.state = LmiState::kBlocking;
  } else if (enforce_tandem && !reading.tandem_ok) {
    reading.state = LmiState::kBlocking;
    reading.tandem_blocking = true;
  } else if (reading.capacity_pct >= 100.0 * params.lmi_warn_fraction) {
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
  reading.blocked_mask |= RaisingDirections(params.geometry, joints, kTravel, kTravelProbe_m,
                                            hook_load_n, hook_world_m, reading.load_moment_n_m);
  reading.blocked_mask |= RaisingDirections(params.geometry, joints, kSlew, kSlewProbe_rad,
                                            hook_load_n, hook_world_m, reading.load_moment_n_m);
  return reading;
}

}  // namespace rig::crane
