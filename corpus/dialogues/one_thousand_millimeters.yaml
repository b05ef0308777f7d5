name: one thousand millimeters
tags: [numbers, move]
world: office
turns:
  - "go forward one thousand millimeters"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward 1 m\.'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
