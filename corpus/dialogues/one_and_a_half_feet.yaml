name: one and a half feet
tags: [do, move, numbers, feet_degrees]
world: office
turns:
  - "move forward one and a half feet"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward 0\.46 m\.'}
program: |
  P(V(1, do Move(0.4572, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
