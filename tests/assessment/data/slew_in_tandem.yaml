# A slew while both cranes hold the vessel (for the assessment test): the shipped lift-off of the
# tailing lift (configs/tailing_lift.yaml), then the main crane slews 6 deg at 80 % of its slew
# speed while the tail crane holds still: the load is dragged sideways between the two hooks.
plan:
  name: slew-in-tandem
  end_time_s: 60
  steps:
    - {at_s: 1.0, crane: main, action: tie}
    - {crane: tail, action: tie}
    - {at_s: 2.0, crane: main, action: goto, axis: hoist, delta_m: -1.0, max_rate: 0.4, ramp_s: 2.0}
    - {crane: tail, action: goto, axis: hoist, delta_m: -1.0, max_rate: 0.4, ramp_s: 2.0}
    - {when: reached, timeout_s: 60}
    - {crane: main, action: goto, axis: slew, delta_deg: 6.0, max_rate: 0.8, ramp_s: 2.0}
    - {crane: main, when: reached, timeout_s: 40}
