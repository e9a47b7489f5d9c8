# Both cranes lift the vessel and keep hoisting for 12 s (tests/integration/authority_tandem.sh).
plan:
  name: tandem-hoist
  end_time_s: 60
  steps:
    - {at_s: 1.0, crane: main, action: tie}
    - {crane: tail, action: tie}
    - {at_s: 2.0, crane: main, action: drive, hoist_up: 0.5, ramp_s: 1.0}
    - {crane: tail, action: drive, hoist_up: 0.5, ramp_s: 1.0}
    - {at_s: 14.0, crane: main, action: stop}
    - {crane: tail, action: stop}
    - {at_s: 16.0, action: end}
