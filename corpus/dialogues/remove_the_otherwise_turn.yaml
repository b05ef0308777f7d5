name: remove the otherwise turn
tags: [act_delete, if, until, turn]
world: office
turns:
  - "drive forward until you see the crate"
  - "if you see the red cone, turn left, otherwise turn right"
  - "take a photo"
  - "remove step 4"
  - "that is all"
replies:
  - {turn: 4, match: 'Deleted step 4 \(turn 90° right\)'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("crate") then 2),
  V(2, if Visible("red cone") then 3 else 4)
  ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
