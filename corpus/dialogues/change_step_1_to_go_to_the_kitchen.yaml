name: change step 1 to go to the kitchen
tags: [change_step, navigate, photo, run]
world: office
turns:
  - "go to the lab"
  - "take a picture"
  - "change step 1 to go to the kitchen"
  - "done"
  - "go"
replies:
  - {turn: 3, match: 'Replaced step 1: go to the lab → go to the kitchen\.'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 3
  said: []
  photos: 1
  near: {landmark: "kitchen", within: 0.5}
