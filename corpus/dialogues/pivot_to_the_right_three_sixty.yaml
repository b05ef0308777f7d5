name: pivot to the right three sixty
tags: [do, turn, numbers]
world: office
turns:
  - "pivot three hundred and sixty degrees to the right"
  - "done"
program: |
  P(V(1, do Move(0, 0, -6.2832, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
