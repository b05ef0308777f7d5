name: before which photo turn around number four
tags: [act_ask, act_insert, photo]
world: office
turns:
  - "go to the red cone"
  - "take a photo"
  - "go to the blue cone"
  - "take a photo"
  - "before the photo, turn around"
  - "number 4"
  - "finished"
replies:
  - {turn: 5, match: 'Do you mean step 2 \(take a photo\) or step 4 \(take a photo\)\?'}
  - {turn: 6, match: 'Inserted before step 4: turn 180° left'}
program: |
  P(V(1, do Navigate("red cone") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("blue cone") then 4)
  ::V(4, do Move(0, 0, 3.1416, 0.5, 0.5) then 5)
  ::V(5, do Photo() then 6)
  ::V(6, end)
  ::nil)
