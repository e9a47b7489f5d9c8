# A lesson for the tailing lift (configs/tailing_lift.yaml, configs/plans/tailing_lift.yaml):
# gusting wind from the side as the vessel starts to tilt, the tail crane's station losing its
# link for a few seconds, then a second try from the moment both rigs were tied.
#   instructor-console --roster R --key instructor.key lesson configs/lessons/gusts_link_backtrack.yaml
lesson:
  name: gusts, a lost link and a second try
  step_timeout_s: 120
  steps:
    - {at_s: 5, do: snapshot, label: rigs tied}
    - {at_s: 12, do: "fault wind --speed 6 --direction 90 --gust 4 --gust-length 4 --period 12 --duration 120"}
    - {when_tilt_deg: 10, do: "fault link --crane tail --duration 4"}
    - {after_s: 8, do: "backtrack 1"}
    - {after_s: 2, do: "fault wind --speed 6 --direction 90 --gust 4 --gust-length 4 --period 12 --duration 120"}
