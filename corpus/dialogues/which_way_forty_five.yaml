name: which way forty five
tags: [hole_direction, turn, feet_degrees]
world: office
turns:
  - "rotate forty five degrees"
  - "to your left"
  - "done"
replies:
  - {turn: 1, match: 'Which way should I turn 45 degrees, left or right\?'}
  - {turn: 2, match: 'Step 1 is now: turn 45° left\.'}
program: |
  P(V(1, do Move(0, 0, 0.7854, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
