name: two point five meters
tags: [do, move, numbers]
world: office
turns:
  - "go forward two point five meters"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward 2\.5 m\.'}
program: |
  P(V(1, do Move(2.5, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
