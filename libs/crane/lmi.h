// Load moment indicator: capacity check and motion blocking, plus the tandem derating check.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cstdint>

#include "crane/crane_params.h"
#include "crane/load_chart.h"

namespace rig::crane {

enum class LmiState : int { kOk = 0, kWarning = 1, kBlocking = 2 };

struct LmiReading {
  double rated_capacity_n = 0.0;   // chart capacity at the working radius times g
  double capacity_pct = 0.0;       // 100 * hook load / rated capacity (1e9 if not rated)
  LmiState state = LmiState::kOk;  // warning from warn_fraction, blocking from block_fraction
  uint32_t blocked_mask = 0;       // BlockBit()s of the motions that raise the load moment
  bool tandem_ok = true;           // tandem_factor * hook load <= rated capacity
  bool tandem_blocking = false;    // blocking because the tandem rule was enforced and broken
  double load_moment_n_m = 0.0;    // horizontal part of (tip - slew axis) x rope force
};

constexpr double kStandardGravity_m_s2 = 9.80665;

// hook_load_n: measured rope tension at the boom tip. hook_world_m: hook block position (gives
// the rope direction). When blocking: hoist up (hoist axis, direction -1) and boom down (luff
// axis, direction +1) are blocked, and each direction of travel and slew whose small motion
// (hook held still) raises load_moment_n_m is blocked. Lowering and raising the boom stay allowed.
// enforce_tandem (a tandem lift whose scenario enforces the rule): a broken tandem rule
// (tandem_factor * hook load over the chart) blocks the same motions as 100 % of the chart.
LmiReading EvaluateLmi(const CraneParams& params, const LoadChart& chart,
                       const std::array<double, kAxisCount>& joints, double hook_load_n,
                       const Eigen::Vector3d& hook_world_m,
                       double gravity_m_s2 = kStandardGravity_m_s2, bool enforce_tandem = false);

// The load moment used above: horizontal norm of (tip - slew axis) x (T * unit(hook - tip)), N m.
double LoadMoment(const CraneGeometry& geometry, const std::array<double, kAxisCount>& joints,
                  double hook_load_n, const Eigen::Vector3d& hook_world_m);

}  // namespace rig::crane
