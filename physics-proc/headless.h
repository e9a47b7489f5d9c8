// Headless mode of physics-proc: run a plan as fast as possible and summarise the lift.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "assessment/assessment.h"
#include "physics/plan.h"
#include "physics/simulation.h"

namespace rig::physics_proc {

struct HeadlessOptions {
  bool progress_bar = false;      // draw a progress bar on stderr (when it is a terminal)
  double max_wall_time_s = 3600;  // give up after this much wall time
  std::string trace_csv;          // if set: one row per trace_period_s of the lift's figures
  double trace_period_s = 0.5;
  assessment::Weights weights;    // of the assessment in the summary
  // The planned tailing curve the assessment compares the tilt with (null: none); borrowed.
  const assessment::TailingCurve* tailing_curve = nullptr;
  // If set: the run's own tailing curve is written there (a lift planner's reference run).
  std::string write_tailing_curve;
};

struct LiftTracker {
  double max_tilt_deg = 0.0;
  double min_clearance_lifted_m = 1e9;  // lowest point of the load while off the saddles
  double peak_share_main = 0.0;
  int64_t steps = 0;
  assessment::Assessor assessor;  // the examiner's figures (libs/assessment)
};

// Updates the tracker after a step.
void Track(const physics::Simulation& sim, LiftTracker* track);

// The session summary without the plan section (real-time sessions have no plan).
nlohmann::json SessionSummary(const physics::Simulation& sim, const LiftTracker& track, double wall_s,
                              const assessment::Weights& weights);

// Runs the plan to its end (or the guard / a plan failure) and returns the summary JSON:
// sim_time_s, steps, wall_time_s, real_time_factor, exploded, max_joint_error_m, state_hash,
// collisions, load{...}, cranes[...], plan{...}, collision_events[...].
nlohmann::json RunHeadless(physics::Simulation* sim, const physics::Plan& plan, const HeadlessOptions& options);

// A summary (headless, real-time, re-simulation) as physics-proc writes it, to its --summary
// file or stdout: every number rounded to the precision its key's unit calls for
// (assessment/summary_precision.h), 2-space JSON. `summary` itself is not changed.
std::string SummaryText(const nlohmann::json& summary);

}  // namespace rig::physics_proc
