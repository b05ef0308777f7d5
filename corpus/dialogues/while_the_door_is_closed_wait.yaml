name: while the door is closed wait
tags: [while, asked, wait, run, run_asked]
world: office
turns:
  - "while the door is closed, wait ten seconds"
  - "then go to the lab"
  - "done"
  - "go"
  - "no"
program: |
  P(V(1, if Asked("is the door closed?") then 2 else 3),
  V(2, do Wait(10) then 1)
  ::V(3, do Navigate("lab") then 4)
  ::V(4, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 4
  said: []
  photos: 0
  near: {landmark: "lab", within: 0.5}
