name: a hundred and eighty to the left
tags: [do, turn, numbers, feet_degrees]
world: office
turns:
  - "turn a hundred and eighty degrees to your left"
  - "and take a photo"
  - "done"
program: |
  P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
