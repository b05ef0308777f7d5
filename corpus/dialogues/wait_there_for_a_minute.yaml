name: wait there for a minute
tags: [navigate, wait, run]
world: office
turns:
  - "go to the kitchen and wait there for a minute"
  - "done"
  - "go"
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Wait(60) then 3)
  ::V(3, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 3
  near: {landmark: "kitchen", within: 0.5}
