# The vibration case of tests/physics/elastic_rope_test.cc: the tandem tailing lift's first half
# with the tail crane's followers running and the main crane stopped at 60 deg of tilt
# (at 80 deg this vessel swings on to hang from the main crane alone, 1.3 m clear, its tail
# sling slack: the tail then carries nothing, and its keep_clearance stops paying out).
plan:
  name: vibration-case
  end_time_s: 1200
  steps:
    - {at_s: 1.0, crane: main, action: tie}
    - {crane: tail, action: tie}
    - {at_s: 2.0, crane: main, action: goto, axis: hoist, delta_m: -1.0, max_rate: 0.4, ramp_s: 2.0}
    - {crane: tail, action: goto, axis: hoist, delta_m: -1.0, max_rate: 0.4, ramp_s: 2.0}
    - {when: reached, timeout_s: 60}
    - {when: settled_below_m_s, value: 0.01, timeout_s: 60}
    - {crane: tail, action: keep_plumb, max_rate: 1.0}
    - {crane: tail, action: keep_clearance, clearance_m: 1.0, max_rate: 1.0}
    - {crane: main, action: goto, axis: hoist, target_m: 24.4, max_rate: 1.0, ramp_s: 5.0}
    - {when: tilt_above_deg, value: 60.0, timeout_s: 600}
    - {crane: main, action: stop}
