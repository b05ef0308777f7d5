name: rotate left until I say stop
tags: [do_until, told, turn, run]
world: office
turns:
  - "keep rotating to the left until I say stop"
  - "then take a picture"
  - "done"
  - "@2 stop"
  - "go"
program: |
  P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Told("stop") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 3
  said: []
  photos: 1
  near: {point: [1.5, 5.25], within: 0.1}
