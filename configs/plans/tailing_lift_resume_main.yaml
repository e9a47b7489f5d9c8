# Resume plan for the MAIN crane's console after it was lost mid-lift (tests/integration
# console_kill_rearm): the main crane's steps of configs/plans/tailing_lift.yaml from the big
# hoist (`goto hoist target_m 24.4`) onward, with the plan-wide waits kept. The tail crane's
# steps are left out: the tail console still runs the full plan. A restarted console claims the
# crane again and re-arms at neutral before the first step drives it.
# The goto targets that are absolute (hoist 24.4 m, slew 40 deg) do not depend on where the
# crane stood when the link was lost; the relative ones come after it and are relative to the
# resumed state, as in the full plan.
plan:
  name: tailing-lift-resume-main
  end_time_s: 1200
  steps:
    # 3. (resumed) Main hoists the top to 24.4 m of rope.
    - {crane: main, action: goto, axis: hoist, target_m: 24.4, max_rate: 1.0, ramp_s: 5.0}
    # 4. Near vertical the tail pays out and lets go (tail console); the main crane then lifts
    #    1.5 m clear.
    - {crane: main, when: reached, timeout_s: 400}
    - {when: tilt_above_deg, value: 88.0, timeout_s: 120}
    - {when: settled_below_m_s, value: 0.01, timeout_s: 120}
    - {crane: main, action: goto, axis: hoist, delta_m: -1.5, max_rate: 0.5, ramp_s: 3.0}
    - {crane: main, when: reached, timeout_s: 60}
    - {when: settled_below_m_s, value: 0.02, timeout_s: 120}
    # 5. Main slews over the foundation and sets the vessel down.
    - {crane: main, action: goto, axis: slew, target_deg: 40.0, max_rate: 0.8, ramp_s: 13.0}
    - {crane: main, when: reached, timeout_s: 200}
    - {when: settled_below_m_s, value: 0.03, timeout_s: 200}
    - {crane: main, action: goto, axis: hoist, delta_m: 3.0, max_rate: 0.2, ramp_s: 3.0}
    - {when: load_supported_above, value: 0.9, timeout_s: 200}
    - {crane: main, action: stop}
    - {when: settled_below_m_s, value: 0.01, timeout_s: 60}
    - {action: end}
