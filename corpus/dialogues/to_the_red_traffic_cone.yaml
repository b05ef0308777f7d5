name: to the red traffic cone
tags: [run, navigate]
world: office
turns:
  - "drive to the red traffic cone"
  - "done"
  - "go"
program: |
  P(V(1, do Navigate("red cone") then 2),
  V(2, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 2
  said: []
  photos: 0
  near: {landmark: "red cone", within: 0.8}
