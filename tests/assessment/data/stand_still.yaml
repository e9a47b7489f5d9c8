# A trainee pair who tie the rigging and never lift (for the assessment test): 20 s of nothing.
plan:
  name: stand-still
  end_time_s: 20
  steps:
    - {at_s: 1.0, crane: main, action: tie}
    - {crane: tail, action: tie}
