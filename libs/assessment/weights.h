// Weights of the assessment: points off per unit of each figure, with the allowance below which a
// figure costs nothing. A training centre sets them in a YAML file (configs/assessment.yaml is the
// default); every key is optional, unknown keys are an error, each value has its range.
#pragma once

#include <string>

namespace rig::assessment {

struct Weights {
  double per_clash = 10.0;                    // each clash incident (clash events < 2 s apart: one)
  double per_clash_depth_cm = 1.0;            // the deepest clash's penetration
  double per_pct_above_90 = 1.0;              // peak % of chart above 90, per crane
  double per_s_at_or_above_90 = 0.2;          // time at or above 90 % of chart, per crane
  double per_lmi_block = 5.0;                 // each time the LMI blocked
  double per_s_tandem_exceeded = 1.0;         // while both cranes hold the load
  double per_s_off_chart = 1.0;               // loaded with the radius outside the chart
  double side_load_allowance_pct = 2.0;       // side load on the boom, % of rated: free up to this
  double per_pct_side_load = 5.0;             // above the allowance
  double liftoff_mismatch_allowance_m_s = 0.01;
  double per_cm_s_liftoff_mismatch = 2.0;     // RMS above the allowance, in cm/s
  double slew_mismatch_allowance_deg_s = 0.1;  // slew rate difference while both hold the load
  double per_deg_s_slew_mismatch = 10.0;       // above the allowance (the slew speed is ~1 deg/s)
  double set_down_allowance_m = 0.05;
  double per_cm_set_down_error = 0.5;         // above the allowance
  double verticality_allowance_deg = 1.0;
  double per_deg_off_vertical = 5.0;          // above the allowance
  double tilt_deviation_allowance_deg = 5.0;  // from the planned tailing curve (when there is one)
  double per_deg_tilt_deviation = 1.0;        // above the allowance
  double target_time_s = 600.0;
  double per_min_over_target = 1.0;
  double per_unsafe_fault = 8.0;              // each fault after which the lift was not kept safe (30 s)
  double fault_reaction_allowance_s = 5.0;    // time from a fault to the trainee's first reaction
  double per_s_fault_reaction = 0.0;          // above the allowance (0: shown, not graded; holding
                                              // still can be the right answer)
  double not_set_down = 100.0;                // the load not standing set down at the end: failed
};

// The weights of `path`; config::ConfigError with file:line, key and range on a bad file.
Weights LoadWeights(const std::string& path);

}  // namespace rig::assessment
