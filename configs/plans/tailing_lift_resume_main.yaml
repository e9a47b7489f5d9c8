# Resume plan for the MAIN crane's console after it was lost mid-lift (tests/integration
# console_kill_rearm): configs/plans/tailing_lift.yaml from the main crane's big hoist
# (`goto hoist target_m 24.4`) onward, with the plan-wide waits. A restarted console claims the
# crane again and re-arms at neutral before the first step drives it.
#
# The tail crane's steps after the big hoist are kept too, although this console drives only the
# main crane: the plan runner of a console follows its partner's goto steps in the shared world
# state, and that is how the main crane knows when the tail has paid out (`crane: tail, when:
# reached`) and so when it may lift clear and slew. Without them the main crane went on to lift
# and slew while the tail was still tied (seen: the tail's settle wait then timed out).
# Absolute targets (hoist 24.4 m, slew 40 deg) do not depend on where the crane stood when the
# link was lost; relative ones are applied, as in the full plan, when the step is reached, from
# the same world state in both consoles.
plan:
  name: tailing-lift-resume-main
  end_time_s: 1200
  steps:
    # 3. (resumed) Main hoists the top to 24.4 m of rope; the tail (its own console) keeps
    #    following plumb and 1 m of clearance.
    - {crane: main, action: goto, axis: hoist, target_m: 24.4, max_rate: 1.0, ramp_s: 5.0}
    # 4. Near vertical the tail pays out, still following plumb, until the main crane carries it
    #    all; then the tail lets go and backs off, and the main crane lifts 1.5 m clear.
    - {crane: main, when: reached, timeout_s: 400}
    - {when: tilt_above_deg, value: 88.0, timeout_s: 120}
    - {crane: main, action: keep_plumb, max_rate: 1.0, travel_m: 0.0}
    - {crane: tail, action: goto, axis: hoist, delta_m: 1.0, max_rate: 0.2, ramp_s: 2.0}
    - {crane: tail, when: reached, timeout_s: 60}
    - {when: settled_below_m_s, value: 0.01, timeout_s: 120}
    - {crane: tail, action: release}
    - {crane: tail, action: stop}
    - {crane: tail, action: goto, axis: travel, delta_m: -6.0, max_rate: 0.5, ramp_s: 3.0}
    - {crane: main, action: goto, axis: hoist, delta_m: -1.5, max_rate: 0.5, ramp_s: 3.0}
    - {crane: main, when: reached, timeout_s: 60}
    - {when: settled_below_m_s, value: 0.02, timeout_s: 120}
    # 5. Main slews over the foundation and sets the vessel down.
    - {crane: main, action: goto, axis: slew, target_deg: 40.0, max_rate: 0.8, ramp_s: 13.0}
    - {crane: main, when: reached, timeout_s: 200}
    - {when: settled_below_m_s, value: 0.03, timeout_s: 200}
    #    Hands off the travel (on its mark by now) before the vessel touches down.
    - {crane: main, action: goto, axis: travel, target_m: 0.0, max_rate: 0.3, ramp_s: 2.0}
    - {crane: main, when: reached, timeout_s: 60}
    - {crane: main, action: goto, axis: hoist, delta_m: 3.0, max_rate: 0.2, ramp_s: 3.0}
    - {when: load_supported_above, value: 0.9, timeout_s: 200}
    # Landed: pay out a little more so the slings go slack, then hands off.
    - {crane: main, action: goto, axis: hoist, delta_m: 0.3, max_rate: 0.2, ramp_s: 1.0}
    - {crane: main, when: reached, timeout_s: 60}
    - {crane: main, action: stop}
    - {when: settled_below_m_s, value: 0.01, timeout_s: 60}
    - {action: end}
