// Load moment indicator: capacity check with a filtered hook-load reading and hysteresis, motion
// blocking, "not rated" outside the chart's radius range, plus the tandem derating check.
//
// The reading the cut-out judges is the moving average of the rope tension at the tip over the
// last lmi_filter_window_s (2 s by default); the raw tension of the step is reported beside it.
// Why a moving window and not a first-order low-pass: see lmi.cc, HookLoadWindow, and
// docs/physics.md.
//
// Model vs state: CraneParams and LoadChart are the constant model; LmiMemory (the window and
// the latches) is state, owned by the caller (physics::SimState), copied, hashed and restored
// with the rest of the simulation.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <vector>

#include "crane/crane_params.h"
#include "crane/load_chart.h"

namespace rig::crane {

// Published as lcmt_crane_state.lmi_state (0..2): keep the values.
enum class LmiState : int { kOk = 0, kWarning = 1, kBlocking = 2 };

// Where the working radius lies against the chart's radius range (both ends included).
enum class ChartRange : int {
  kRated = 0,             // chart.min_radius_m() <= R <= chart.max_radius_m()
  kBelowFirstRadius = 1,  // boom steeper than any rated configuration: not rated
  kBeyondLastRadius = 2,  // beyond the last radius, or R not a number: not rated
};

// "rated", "below the first chart radius", "beyond the last chart radius".
const char* ChartRangeName(ChartRange range);

// The hook-load filter: a moving average of the last samples_n.size() raw readings (one per
// step), kept as a ring buffer with its running sum.
struct HookLoadWindow {
  std::vector<double> samples_n;  // ring buffer, N
  size_t next = 0;                // index the next sample overwrites
  double sum_n = 0.0;             // sum of samples_n
  bool primed = false;            // false until the first finite sample filled the window
};

// What the LMI remembers from one step to the next.
struct LmiMemory {
  HookLoadWindow window;
  bool overload_latched = false;  // set at block_fraction, cleared below release_fraction
  bool tandem_latched = false;    // tandem rule broken; cleared with the same relative margin
  bool warning_latched = false;   // set at warn_fraction, cleared below warn_release_fraction
};

struct LmiReading {
  ChartRange chart_range = ChartRange::kRated;
  bool rated = true;  // chart_range == kRated
  double working_radius_m = 0.0;
  double rated_capacity_n = 0.0;      // chart capacity at the working radius times g; 0 if not rated
  double hook_load_n = 0.0;           // raw: rope tension at the tip this step (dynamic)
  double filtered_hook_load_n = 0.0;  // the window's mean (quasi-static): what the cut-out judges
  // 100 * load / rated capacity, raw and filtered. 1e9 when not rated or the load is not a finite
  // number: a fail-safe value for readers that look at the percentage only.
  double capacity_pct = 0.0;
  double filtered_capacity_pct = 0.0;
  LmiState state = LmiState::kOk;  // see EvaluateLmi
  uint32_t blocked_mask = 0;       // BlockBit()s of the motions that raise the load moment
  bool tandem_ok = true;           // tandem_factor * filtered load <= rated capacity (no latch)
  bool tandem_blocking = false;    // blocking only because the enforced tandem rule is broken
  double load_moment_n_m = 0.0;    // horizontal part of (tip - slew axis) x filtered rope force
};

constexpr double kStandardGravity_m_s2 = 9.80665;

// The LMI's memory for a crane stepped every dt_s: a window of
// max(1, round(params.lmi_filter_window_s / dt_s)) samples, not primed, nothing latched.
LmiMemory MakeLmiMemory(const CraneParams& params, double dt_s);

// Adds one raw hook-load sample (N) to the window. The first finite sample fills the whole
// window (as if the load had hung there before: no start-up ramp from zero). Non-finite samples
// are not added (EvaluateLmi blocks on them).
void PushHookLoad(double hook_load_n, HookLoadWindow* window);

// Mean of the window, N; 0 before the first sample.
double FilteredHookLoad(const HookLoadWindow& window);

// The stateful LMI: judges filtered_hook_load_n = FilteredHookLoad(memory->window) (push this
// step's sample first) against the chart at the working radius and updates the latches.
//   blocking: not rated (outside the chart's radius range), a non-finite load or hook position,
//     the overload latch (set at >= 100 * lmi_block_fraction %, cleared only below
//     100 * lmi_release_fraction %), or, with enforce_tandem, the tandem latch (set when
//     tandem_factor * load exceeds the chart, cleared below lmi_release_fraction /
//     lmi_block_fraction of it);
//   warning: the warning latch (set at >= lmi_warn_fraction, cleared below
//     lmi_warn_release_fraction);
//   ok otherwise.
// The latch update is idempotent: evaluating twice with the same memory and inputs gives the
// same reading and memory (Simulation::Restore relies on it).
// When blocking: hoist up (hoist axis, direction -1) and boom down (luff axis, direction +1) are
// blocked, and each direction of travel and slew whose small motion (hook held still) raises
// load_moment_n_m. Lowering and raising the boom stay allowed, also outside the chart.
// hook_load_n: raw rope tension at the tip this step. hook_world_m: hook block position (gives
// the rope direction).
LmiReading EvaluateLmi(const CraneParams& params, const LoadChart& chart, const std::array<double, kAxisCount>& joints,
                       double hook_load_n, const Eigen::Vector3d& hook_world_m, double gravity_m_s2,
                       bool enforce_tandem, LmiMemory* memory);

// A fresh LMI whose reading has settled at hook_load_n (raw = filtered, nothing latched): the
// thresholds without hysteresis. For one-shot checks and tests.
LmiReading EvaluateLmi(const CraneParams& params, const LoadChart& chart,
                       const std::array<double, kAxisCount>& joints, double hook_load_n,
                       const Eigen::Vector3d& hook_world_m,
                       double gravity_m_s2 = kStandardGravity_m_s2, bool enforce_tandem = false);

// The load moment used above: horizontal norm of (tip - slew axis) x (T * unit(hook - tip)), N m.
double LoadMoment(const CraneGeometry& geometry, const std::array<double, kAxisCount>& joints,
                  double hook_load_n, const Eigen::Vector3d& hook_world_m);

}  // namespace rig::crane
