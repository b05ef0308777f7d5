name: coffee machine in the cafe
tags: [run, navigate, photo]
world: coffee
turns:
  - "head over to the coffee machine"
  - "and send me a picture"
  - "done"
  - "go"
program: |
  P(V(1, do Navigate("coffee machine") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
run:
  world: coffee
  status: terminated
  vertex: 3
  said: []
  photos: 1
  near: {landmark: "coffee machine", within: 0.8}
