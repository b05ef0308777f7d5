name: through the office door to the water bottle
tags: [run, navigate]
world: office
turns:
  - "go through the office door"
  - "and then go to the water bottle"
  - "done"
  - "go"
program: |
  P(V(1, do Navigate("office door") then 2),
  V(2, do Navigate("water bottle") then 3)
  ::V(3, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 3
  said: []
  photos: 0
  near: {landmark: "water bottle", within: 0.8}
