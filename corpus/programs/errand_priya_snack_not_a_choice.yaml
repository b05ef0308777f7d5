about: >-
  Priya's snack topic says fruit, which is not among the choices yes / no: the answer is not one of
  them, so the Ask has no result and the teacher is asked (answers yes).
program: errand_priya_snack_not_a_choice.ig
tags: [errand, navigate, ask, keep, teacher, is, say, run]
traces:
  - input: ["yes"]
    ends: terminated
    vertex: 7
    actions:
      - Navigate("Priya's office")
      - Ask("Priya", "Would you like a snack?", ["yes", "no"])
      - Navigate("home")
      - Say("Priya would like a snack")
run:
  world: building
  status: terminated
  vertex: 7
  said:
    - "Priya, would you like a snack?"
    - "Priya would like a snack"
  answers: ["yes"]
  kept: {"snack/Priya": "yes"}
  asked: ["Priya: Would you like a snack? → no answer I know of: asked you"]
  max_time: 1500
