name: straight five feet right forty five snap
tags: [do, move, turn, photo, feet_degrees]
world: office
turns:
  - "go straight for five feet"
  - "turn right 45 degrees"
  - "snap a photo"
  - "and then stop"
replies:
  - {turn: 2, match: 'Added step 2: turn 45° right\.'}
  - {turn: 4, match: 'Done: that is the whole task \(3 steps\)\.'}
program: |
  P(V(1, do Move(1.524, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, -0.7854, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
