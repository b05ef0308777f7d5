name: a control character inside a word gap
tags: [bad_input, turn]
world: office
turns:
  - "turn\x01 left"
  - "done"
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
