name: which way to the right
tags: [hole_direction, turn, feet_degrees]
world: office
turns:
  - "turn ninety degrees"
  - "to the right"
  - "take a picture"
  - "done"
replies:
  - {turn: 1, match: 'Which way should I turn 90 degrees, left or right\?'}
  - {turn: 2, match: 'Step 1 is now: turn 90° right\.'}
program: |
  P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
