name: before the photo drive until the red cone
tags: [act_insert, until, photo]
world: office
turns:
  - "face north"
  - "take a photo"
  - "turn around"
  - "before the photo, drive forward until you see the red cone"
  - "that's all"
replies:
  - {turn: 4, match: 'Inserted before step 2: move forward until I see the red cone'}
program: |
  P(V(1, do Face(1.5708) then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) until Visible("red cone") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Move(0, 0, 3.1416, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
