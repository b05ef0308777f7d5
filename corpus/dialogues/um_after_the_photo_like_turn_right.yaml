name: um after the photo like turn right
tags: [act_insert, turn, photo, fillers]
world: office
turns:
  - "go to the red cone"
  - "take a photo"
  - "go to the blue cone"
  - "um, after the photo, like, turn right"
  - "ok yeah that's all"
replies:
  - {turn: 4, match: 'Inserted after step 2: turn 90° right'}
program: |
  P(V(1, do Navigate("red cone") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
  ::V(4, do Navigate("blue cone") then 5)
  ::V(5, end)
  ::nil)
