# The main crane's hook alone (nothing tied) on the tailing lift (configs/tailing_lift.yaml), for
# the station-fault test: two identical hoisting steps, the second under a 0.3 s command latency
# injected by the instructor; then the hook hangs still while the test cuts the link, scales the
# LMI reading and sticks the slew control; a third hoisting step is cut by an engine stall, whose
# restart needs the sticks at neutral (the plan's stop at 29 s), then a fourth step hoists again.
plan:
  name: station-faults
  end_time_s: 60
  steps:
    - {at_s: 2.0, crane: main, action: drive, hoist_up: 0.5}
    - {at_s: 3.0, crane: main, action: stop}
    - {at_s: 7.0, crane: main, action: drive, hoist_up: 0.5}
    - {at_s: 8.0, crane: main, action: stop}
    - {at_s: 26.0, crane: main, action: drive, hoist_up: 0.5}
    - {at_s: 29.0, crane: main, action: stop}
    - {at_s: 31.0, crane: main, action: drive, hoist_up: 0.5}
    - {at_s: 32.0, crane: main, action: stop}
    - {at_s: 40.0, action: end}
