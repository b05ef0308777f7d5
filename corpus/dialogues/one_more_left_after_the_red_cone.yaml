name: one more left after the red cone
tags: [act_repeat, loop, photo, turn]
world: office
turns:
  - "drive forward until you see the red cone"
  - "take a picture"
  - "turn left"
  - "one more time"
  - "done with this one"
replies:
  - {turn: 4, match: 'Added step 4: turn 90° left'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("red cone") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
  ::V(4, do Move(0, 0, 1.5708, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
