name: which way left
tags: [hole_direction, turn]
world: office
turns:
  - "turn"
  - "left"
  - "done"
replies:
  - {turn: 1, match: 'Which way should I turn, left or right\?'}
  - {turn: 2, match: 'Step 1 is now: turn 90° left\.'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
