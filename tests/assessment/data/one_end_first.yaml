# A bad lift-off on the tailing lift (configs/tailing_lift.yaml) for the assessment test: the main
# crane hoists its end 1.5 m while the tail crane waits, tipping the vessel on its saddles; the
# tail follows ten seconds later.
plan:
  name: one-end-first
  end_time_s: 40
  steps:
    - {at_s: 1.0, crane: main, action: tie}
    - {crane: tail, action: tie}
    - {at_s: 2.0, crane: main, action: goto, axis: hoist, delta_m: -1.5, max_rate: 0.6, ramp_s: 1.0}
    - {crane: main, when: reached, timeout_s: 30}
    - {at_s: 12.0, crane: tail, action: goto, axis: hoist, delta_m: -1.0, max_rate: 0.4, ramp_s: 2.0}
    - {crane: tail, when: reached, timeout_s: 30}
