name: stutters
tags: [do, move, turn, noise, feet_degrees]
world: office
turns:
  - "mo- move forward five feet"
  - "t- turn right"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward 1\.52 m\.'}
  - {turn: 2, match: 'Added step 2: turn 90° right\.'}
program: |
  P(V(1, do Move(1.524, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
