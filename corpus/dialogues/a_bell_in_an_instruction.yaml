name: a bell in an instruction
tags: [bad_input, turn, noise]
world: office
turns:
  - "turn left\x07 please"
  - "done"
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
