name: two pictures two left turns
tags: [do, turn, photo, noise]
world: office
turns:
  - "robot turn left"
  - "take a picture"
  - "turn left"
  - "take another picture"
  - "that's all"
replies:
  - {turn: 5, match: 'Done: that is the whole task \(4 steps\)\.'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
