about: >-
  Tom is away today (present false): in his office (office 2) the robot finds nobody to ask, says
  nothing, keeps "not here", and the Is branch on "not here" reports it.
program: errand_tom_away.ig
tags: [errand, navigate, ask, keep, away, is, hole, say, run]
traces:
  - input: ["not here"]
    ends: terminated
    vertex: 7
    actions:
      - Navigate("Tom's office")
      - Ask("Tom", "Can you make the 3 o'clock meeting?", ["yes", "no"])
      - Navigate("home")
      - Say("Tom is not in today")
  - input: ["yes"]
    ends: terminated
    vertex: 7
    actions:
      - Navigate("Tom's office")
      - Ask("Tom", "Can you make the 3 o'clock meeting?", ["yes", "no"])
      - Navigate("home")
      - Say("Tom said yes")
run:
  world: building
  status: terminated
  vertex: 7
  said: ["Tom is not in today"]
  kept: {"meeting/Tom": "not here"}
  asked: ["Tom: Can you make the 3 o'clock meeting? → not here"]
  max_time: 1500
