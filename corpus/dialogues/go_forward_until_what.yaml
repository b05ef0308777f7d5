name: go forward until what
tags: [hole_distance, do_until]
world: office
turns:
  - "go forward until"
  - "you see the blue cone"
  - "done"
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("blue cone") then 2),
  V(2, end)
  ::nil)
