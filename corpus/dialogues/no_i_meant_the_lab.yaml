name: no i meant the lab
tags: [correction, navigate, run]
world: office
turns:
  - "go to the kitchen"
  - "no, I meant the lab"
  - "that's all"
  - "go"
replies:
  - {turn: 2, match: 'Changed step 1: go to the kitchen → go to the lab\.'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 2
  said: []
  photos: 0
  near: {landmark: "lab", within: 0.5}
