name: three feet turn left photo
tags: [do, move, turn, photo, feet_degrees, end]
world: office
turns:
  - "move forward three feet"
  - "turn left ninety degrees"
  - "take a photo"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward 0\.91 m\.'}
  - {turn: 2, match: 'Added step 2: turn 90° left\.'}
  - {turn: 4, match: 'Done: that is the whole task \(3 steps\)\.'}
program: |
  P(V(1, do Move(0.9144, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
