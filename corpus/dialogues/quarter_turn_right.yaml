name: quarter turn right
tags: [do, turn]
world: office
turns:
  - "do a quarter turn right"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: turn 90° right\.'}
program: |
  P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
