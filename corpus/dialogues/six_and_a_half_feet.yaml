name: six and a half feet
tags: [numbers, move, feet_degrees]
world: office
turns:
  - "drive forward six and a half feet"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward 1\.98 m\.'}
program: |
  P(V(1, do Move(1.9812, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
