name: a cut off word
tags: [noise, move, feet_degrees]
world: office
turns:
  - "go forward ten f- ten feet"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward 3\.05 m\.'}
program: |
  P(V(1, do Move(3.048, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
