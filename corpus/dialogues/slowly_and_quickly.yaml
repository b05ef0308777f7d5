name: slowly and quickly
tags: [do, move, turn]
world: office
turns:
  - "go forward slowly two meters"
  - "quickly turn right forty five degrees"
  - "done"
program: |
  P(V(1, do Move(2, 0, 0, 0.2, 0.2) then 2),
  V(2, do Move(0, 0, -0.7854, 0.7, 3) then 3)
  ::V(3, end)
  ::nil)
