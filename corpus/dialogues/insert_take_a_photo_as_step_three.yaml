name: insert take a photo as step three
tags: [act_insert, photo, navigate]
world: office
turns:
  - "go to the storeroom"
  - "turn around"
  - "go to the lab"
  - "insert take a photo as step 3"
  - "all done"
replies:
  - {turn: 4, match: 'Inserted before step 3: take a photo'}
program: |
  P(V(1, do Navigate("storeroom") then 2),
  V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Navigate("lab") then 5)
  ::V(5, end)
  ::nil)
