name: stop and do nothing
tags: [run, run_stop, turn]
world: office
turns:
  - "turn around"
  - "then take a picture"
  - "done"
  - "@1 stop, nothing"
  - "go"
program: |
  P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
run:
  world: office
  status: interrupted
  vertex: 1
  said: []
  photos: 0
