about: >-
  Maya (the design lab, "Maya's lab") has no snack answer: the teacher picks crisps, one of the choices.
program: errand_maya_snack_teacher.ig
tags: [errand, navigate, ask, choices, keep, teacher, hole, say, run]
traces:
  - input: ["crisps"]
    ends: terminated
    vertex: 5
    actions:
      - Navigate("Maya's lab")
      - Ask("Maya", "Which snack would you like?", ["fruit", "crisps", "chocolate"])
      - Navigate("home")
      - Say("Maya would like crisps")
run:
  world: building
  status: terminated
  vertex: 5
  said:
    - "Maya, which snack would you like?"
    - "Maya would like crisps"
  answers: ["crisps"]
  kept: {"snack/Maya": "crisps"}
  asked: ["Maya: Which snack would you like? → no answer I know of: asked you"]
  max_time: 1500
