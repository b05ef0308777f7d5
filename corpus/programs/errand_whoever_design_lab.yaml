about: >-
  Ask("", ...) in the design lab: Navigate ends at (5.5, 22.0), 1.0 m from Maya at (6.5, 21.8) and 2.5 m
  from Jun at (3.0, 21.5) (Leo is away), so Maya is asked, by name, and says coffee.
program: errand_whoever_design_lab.ig
tags: [errand, navigate, ask, whoever, choices, keep, design_lab, hole, say, run]
traces:
  - input: ["coffee"]
    ends: terminated
    vertex: 5
    actions:
      - Navigate("design lab")
      - Ask("", "Would you like tea or coffee?", ["tea", "coffee"])
      - Navigate("home")
      - Say("Someone in the design lab would like coffee")
run:
  world: building
  status: terminated
  vertex: 5
  said:
    - "Maya, would you like tea or coffee?"
    - "Someone in the design lab would like coffee"
  kept: {"drink": "coffee"}
  asked: ["Maya: Would you like tea or coffee? → coffee"]
  max_time: 1500
