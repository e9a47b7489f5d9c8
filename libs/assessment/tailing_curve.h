// The planned tailing curve of a lift: the load's tilt from horizontal against the main hook's
// rise above where it was when the load left its supports, while both cranes hold it. A lift
// planner records it from the plan's reference run (physics-proc --headless --plan P
// --write-tailing-curve P_curve.yaml); the assessment compares a trainee's tilt at the same rise
// with it: a tail that does not come in or down in step with the main hoist shows as tilt behind
// the curve, one that leads it as tilt ahead. Only up to the curve's last rise: near vertical the
// tail comes in with the main hook still, and the tilt is no longer a function of the rise.
//
//   tailing_curve:
//     source: "configs/plans/tailing_lift.yaml"   # what it was recorded from (informational)
//     points:                                     # [rise_m, tilt_deg], rise increasing
//       - [0.0, 0.4]
//       - [0.5, 2.1]
#pragma once

#include <string>
#include <vector>

#include "physics/simulation.h"

namespace rig::assessment {

struct TailingCurve {
  std::vector<double> rise_m, tilt_deg;  // rise strictly increasing
  std::string source;
  bool empty() const { return rise_m.size() < 2; }
  // Linear between points, clamped at the ends. The curve must not be empty.
  double TiltAt(double rise_m) const;
};

// The curve of `path`; config::ConfigError with file:line, key and rule (at least 2 points,
// rise increasing, tilt in [-10, 100] deg).
TailingCurve LoadTailingCurve(const std::string& path);
// Writes `curve`; false with *error if the file cannot be written.
bool WriteTailingCurve(const std::string& path, const TailingCurve& curve, std::string* error);

// The tandem phase as the curve sees it: both cranes' slings tied and the load off its supports
// (under 10 % of its weight on them). Update after each step; `rise_m` is the main hook's height
// above its height at the first step of the phase.
class TailingPhase {
 public:
  // True while in the phase.
  bool Update(const physics::Simulation& sim);
  double rise_m() const { return rise_m_; }

 private:
  bool started_ = false;
  double z0_m_ = 0.0, rise_m_ = 0.0;
};

// Records a curve from a run: a point each time the rise passes the last one by step_m.
class TailingCurveRecorder {
 public:
  explicit TailingCurveRecorder(double step_m = 0.25) : step_m_(step_m) {}
  void AfterStep(const physics::Simulation& sim);
  const TailingCurve& curve() const { return curve_; }

 private:
  double step_m_;
  TailingPhase phase_;
  TailingCurve curve_;
};

}  // namespace rig::assessment
