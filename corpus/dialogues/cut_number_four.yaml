name: cut number four
tags: [act_delete, photo, navigate, terse]
world: office
turns:
  - "go to the crate"
  - "take a photo"
  - "go to the blue cone"
  - "take a photo"
  - "go to the charging dock"
  - "cut number 4"
  - "that's all folks"
replies:
  - {turn: 6, match: 'Deleted step 4 \(take a photo\)'}
program: |
  P(V(1, do Navigate("crate") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("blue cone") then 4)
  ::V(4, do Navigate("charging dock") then 5)
  ::V(5, end)
  ::nil)
