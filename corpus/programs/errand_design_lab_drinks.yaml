about: >-
  The design lab (by its alias "design studio"), asked in another order: Leo away, Maya coffee, Jun tea.
program: errand_design_lab_drinks.ig
tags: [errand, navigate, ask, choices, keep, several, design_lab, away, which, each, hole, say, run]
traces:
  - input: ["not here", "coffee", "tea"]
    ends: terminated
    vertex: 8
    actions:
      - Navigate("design studio")
      - Ask("Leo", "Would you like tea or coffee?", ["tea", "coffee"])
      - Ask("Maya", "Would you like tea or coffee?", ["tea", "coffee"])
      - Ask("Jun", "Would you like tea or coffee?", ["tea", "coffee"])
      - Navigate("home")
      - Say("Tea for Jun, coffee for Maya")
      - 'Say("Leo: not here, Maya: coffee and Jun: tea")'
run:
  world: building
  status: terminated
  vertex: 8
  said:
    - "Maya, would you like tea or coffee?"
    - "Jun, would you like tea or coffee?"
    - "Tea for Jun, coffee for Maya"
    - "Leo: not here, Maya: coffee and Jun: tea"
  kept: {"drink/Leo": "not here", "drink/Maya": "coffee", "drink/Jun": "tea"}
  asked:
    - "Leo: Would you like tea or coffee? → not here"
    - "Maya: Would you like tea or coffee? → coffee"
    - "Jun: Would you like tea or coffee? → tea"
  max_time: 1500
