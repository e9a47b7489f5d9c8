# Weights of the lift assessment (libs/assessment/weights.h): points off a score of 100 per unit
# of each figure, free up to its allowance. Every key is optional (these are the defaults); a
# training centre copies this file and passes it with physics-proc --assessment-weights FILE.
assessment:
  per_clash: 10.0                      # each clash incident of a rope, hook, load or boom with steel, the ground or the other crane
  per_clash_depth_cm: 1.0              # the deepest clash's penetration
  per_pct_above_90: 1.0                # peak LMI reading above 90 % of chart, per crane
  per_s_at_or_above_90: 0.2            # seconds at or above 90 % of chart, per crane
  per_lmi_block: 5.0                   # each time the LMI blocked
  per_s_tandem_exceeded: 1.0           # seconds the tandem rule (1.2 x hook load within chart) was broken, both cranes holding
  per_s_off_chart: 1.0                 # seconds loaded (over 10 % of the load) with the radius outside the chart
  side_load_allowance_pct: 2.0         # the hoist line's pull across the vertical, % of rated capacity, free up to this
  per_pct_side_load: 5.0
  liftoff_mismatch_allowance_m_s: 0.01 # hoist speed difference at lift-off (peak), free up to this
  per_cm_s_liftoff_mismatch: 2.0
  slew_mismatch_allowance_deg_s: 0.1   # slew lead / lag: the two slew rates' difference while both hold the load in the air
  per_deg_s_slew_mismatch: 10.0
  set_down_allowance_m: 0.05           # bottom centre to the foundation's centre, horizontal
  per_cm_set_down_error: 0.5
  verticality_allowance_deg: 1.0
  per_deg_off_vertical: 5.0
  tilt_deviation_allowance_deg: 5.0    # the load's tilt off the planned tailing curve (physics-proc --tailing-curve), free up to this
  per_deg_tilt_deviation: 1.0
  target_time_s: 600.0
  per_min_over_target: 1.0
  per_unsafe_fault: 8.0                # each injected fault after which the lift was not kept safe for 30 s (a clash, an LMI block, the tandem rule broken)
  fault_reaction_allowance_s: 5.0      # from a fault to the trainee's first stick change or e-stop
  per_s_fault_reaction: 0.0            # above the allowance; 0: reported, not graded (holding still can be right)
  not_set_down: 100.0                  # the load not standing set down at the end: the lift is failed
