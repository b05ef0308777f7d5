about: >-
  Errand with choices: "a cup of tea or coffee" holds Hannah's "tea or coffee" topic as whole words; she
  says tea (office 12). The hole is filled inside both branches.
program: errand_hannah_cup_of_tea.ig
tags: [errand, navigate, ask, choices, keep, is, hole, say, run]
traces:
  - input: ["tea"]
    ends: terminated
    vertex: 7
    actions:
      - Navigate("Hannah's office")
      - Ask("Hannah", "Would you like a cup of tea or coffee?", ["tea", "coffee"])
      - Navigate("home")
      - Say("Hannah would like a cup of tea")
  - input: ["coffee"]
    ends: terminated
    vertex: 7
    actions:
      - Navigate("Hannah's office")
      - Ask("Hannah", "Would you like a cup of tea or coffee?", ["tea", "coffee"])
      - Navigate("home")
      - Say("Hannah would rather have coffee")
run:
  world: building
  status: terminated
  vertex: 7
  said:
    - "Hannah, would you like a cup of tea or coffee?"
    - "Hannah would like a cup of tea"
  kept: {"drink/Hannah": "tea"}
  asked: ["Hannah: Would you like a cup of tea or coffee? → tea"]
  max_time: 1500
