about: >-
  Errand with choices: Sofia (office 6) wants chocolate, so the robot crosses the building to the kitchen
  before coming home.
program: errand_sofia_snack.ig
tags: [errand, navigate, ask, choices, keep, is, hole, say, run]
traces:
  - input: ["chocolate"]
    ends: terminated
    vertex: 8
    actions:
      - Navigate("Sofia's office")
      - 'Ask("Sofia", "Which snack would you like: fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"])'
      - Navigate("kitchen")
      - Say("chocolate for Sofia, from the kitchen")
      - Navigate("home")
      - Say("Sofia would like chocolate")
  - input: ["fruit"]
    ends: terminated
    vertex: 8
run:
  world: building
  status: terminated
  vertex: 8
  said:
    - "Sofia, which snack would you like: fruit, crisps or chocolate?"
    - "chocolate for Sofia, from the kitchen"
    - "Sofia would like chocolate"
  kept: {"snack/Sofia": "chocolate"}
  asked: ["Sofia: Which snack would you like: fruit, crisps or chocolate? → chocolate"]
  max_time: 1500
