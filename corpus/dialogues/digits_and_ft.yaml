name: digits and ft
tags: [do, move, turn, photo, feet_degrees]
world: office
turns:
  - "move forward 5 ft"
  - "turn right 90 degrees"
  - "send photo"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward 1\.52 m\.'}
  - {turn: 2, match: 'Added step 2: turn 90° right\.'}
program: |
  P(V(1, do Move(1.524, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
