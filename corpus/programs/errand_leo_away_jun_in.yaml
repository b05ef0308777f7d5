about: >-
  Two people of the design lab: Leo is away (not here, nothing said), Jun is in and says yes to lunch.
program: errand_leo_away_jun_in.ig
tags: [errand, navigate, ask, keep, away, design_lab, hole, say, run]
traces:
  - input: ["not here", "yes"]
    ends: terminated
    vertex: 6
    actions:
      - Navigate("design lab")
      - Ask("Leo", "Are you coming to lunch?", ["yes", "no"])
      - Ask("Jun", "Are you coming to lunch?", ["yes", "no"])
      - Navigate("home")
      - 'Say("Leo: not here, Jun: yes")'
run:
  world: building
  status: terminated
  vertex: 6
  said:
    - "Jun, are you coming to lunch?"
    - "Leo: not here, Jun: yes"
  kept: {"lunch/Leo": "not here", "lunch/Jun": "yes"}
  asked:
    - "Leo: Are you coming to lunch? → not here"
    - "Jun: Are you coming to lunch? → yes"
  max_time: 1500
