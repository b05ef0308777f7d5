about: >-
  Everyone in the design lab: Jun says fruit, Maya has no snack answer (the teacher says chocolate), Leo
  is away (not here); {each snack} lists all three.
program: errand_design_lab_snacks.ig
tags: [errand, navigate, ask, choices, keep, several, design_lab, away, teacher, each, count, hole, say, run]
traces:
  - input: ["fruit", "chocolate", "not here"]
    ends: terminated
    vertex: 8
    actions:
      - Navigate("design lab")
      - Ask("Jun", "Which snack would you like?", ["fruit", "crisps", "chocolate"])
      - Ask("Maya", "Which snack would you like?", ["fruit", "crisps", "chocolate"])
      - Ask("Leo", "Which snack would you like?", ["fruit", "crisps", "chocolate"])
      - Navigate("home")
      - 'Say("Jun: fruit, Maya: chocolate and Leo: not here")'
      - Say("1 of the 3 want fruit")
run:
  world: building
  status: terminated
  vertex: 8
  said:
    - "Jun, which snack would you like?"
    - "Maya, which snack would you like?"
    - "Jun: fruit, Maya: chocolate and Leo: not here"
    - "1 of the 3 want fruit"
  answers: ["chocolate"]
  kept: {"snack/Jun": "fruit", "snack/Maya": "chocolate", "snack/Leo": "not here"}
  asked:
    - "Jun: Which snack would you like? → fruit"
    - "Maya: Which snack would you like? → no answer I know of: asked you"
    - "Leo: Which snack would you like? → not here"
  max_time: 1500
