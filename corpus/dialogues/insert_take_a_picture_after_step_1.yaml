name: insert take a picture after step 1
tags: [insert_step, navigate, photo]
world: office
turns:
  - "go to the kitchen"
  - "go to the lab"
  - "insert take a picture after step 1"
  - "done"
replies:
  - {turn: 3, match: 'Inserted after step 1: take a photo\.'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("lab") then 4)
  ::V(4, end)
  ::nil)
