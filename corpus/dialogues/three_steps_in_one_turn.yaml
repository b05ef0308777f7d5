name: three steps in one turn
tags: [do, turn, move, photo, feet_degrees]
world: office
turns:
  - "turn right ninety degrees, go forward three feet, take a picture"
  - "that's all"
replies:
  - {turn: 1, match: 'Added steps 1\-3: turn 90° right; move forward 0\.91 m; take a photo\.'}
program: |
  P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
  V(2, do Move(0.9144, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
