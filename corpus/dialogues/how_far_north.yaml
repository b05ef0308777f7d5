name: how far north
tags: [hole_distance, face, move]
world: office
turns:
  - "go north"
  - "one meter"
  - "done"
replies:
  - {turn: 1, match: 'How far'}
  - {turn: 2, match: 'Step 2 is now: move forward 1 m\.'}
program: |
  P(V(1, do Face(1.5708) then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
