# An e-stop drill on the tailing lift (configs/tailing_lift.yaml) for the authority tests: both
# cranes lift the vessel off its saddles and keep hoisting; station-b tries to let go of its
# rigging (refused: its slings carry the vessel); station-b presses its e-stop (the
# vessel hangs on both: both cranes must stop); station-a tries to reset it (refused: not its
# e-stop); station-b resets it; both re-arm, lower a little and hoist again; the instructor's
# e-stop (sim 30 s) and reset (36 s) come from the test (instructor-console) while they hoist.
plan:
  name: e-stop-drill
  end_time_s: 120
  steps:
    - {at_s: 1.0, crane: main, action: tie}
    - {crane: tail, action: tie}
    - {at_s: 2.0, crane: main, action: drive, hoist_up: 0.4, ramp_s: 1.0}
    - {crane: tail, action: drive, hoist_up: 0.4, ramp_s: 1.0}
    - {at_s: 9.0, crane: tail, action: release}
    - {at_s: 12.0, crane: tail, action: e_stop}
    - {at_s: 16.0, crane: main, action: e_stop_reset}
    - {at_s: 20.0, crane: tail, action: e_stop_reset}
    - {at_s: 22.0, crane: main, action: drive, hoist_up: -0.3, ramp_s: 1.0}
    - {crane: tail, action: drive, hoist_up: -0.3, ramp_s: 1.0}
    - {at_s: 27.0, crane: main, action: drive, hoist_up: 0.3, ramp_s: 1.0}
    - {crane: tail, action: drive, hoist_up: 0.3, ramp_s: 1.0}
    - {at_s: 42.0, crane: main, action: stop}
    - {crane: tail, action: stop}
    - {at_s: 44.0, action: end}
