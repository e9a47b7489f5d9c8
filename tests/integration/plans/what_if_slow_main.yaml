# A what-if continuation (physics-proc --resimulate SESSION --from T --plan this): the shipped
# plan (configs/plans/tailing_lift.yaml) from its step 3, the main crane's big hoist, at half the
# stick (max_rate 0.5 instead of 1.0): "what if the main had hoisted the top more slowly here?".
# Its steps carry no at_s: they run from the recorded state at T, both rigs already tied and the
# vessel lifted clear of its saddles (T after the shipped plan's step 2, e.g. 40 s).
plan:
  name: what-if-slow-main-hoist
  end_time_s: 1500
  steps:
    # 3. Main hoists the top; the tail walks in keeping its line plumb and the tail 1 m up.
    - {crane: tail, action: keep_plumb, max_rate: 1.0}
    - {crane: tail, action: keep_clearance, clearance_m: 1.0, max_rate: 1.0}
    - {crane: main, action: goto, axis: hoist, target_m: 24.4, max_rate: 0.5, ramp_s: 5.0}
    # 4. Near vertical the tail pays out, still following plumb, until the main crane carries it
    #    all; then the tail lets go and backs off, and the main crane lifts 1.5 m clear.
    - {crane: main, when: reached, timeout_s: 400}
    - {when: tilt_above_deg, value: 88.0, timeout_s: 120}
    #    Swinging up to vertical sets the vessel swinging along the track (about 0.7 m, 10 s):
    #    the main crane catches it by travelling under it, keeping its own line plumb, and drifts
    #    back to the track mark the set-down was planned from as the swing dies.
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
