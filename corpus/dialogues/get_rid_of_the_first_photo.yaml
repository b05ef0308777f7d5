name: get rid of the first photo
tags: [act_delete, photo, ordinal]
world: office
turns:
  - "take a photo"
  - "turn around"
  - "take another photo"
  - "go to the charging dock"
  - "get rid of the first photo"
  - "ok that's everything"
replies:
  - {turn: 5, match: 'Deleted step 1 \(take a photo\)'}
program: |
  P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("charging dock") then 4)
  ::V(4, end)
  ::nil)
