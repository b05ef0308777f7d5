name: bump into something and say ouch
tags: [do_until, obstacle, say, run]
world: office
turns:
  - "drive forward until you bump into something"
  - "and say ouch"
  - "done"
  - "go"
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
  V(2, do Say("ouch") then 3)
  ::V(3, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 3
  said: ["ouch"]
  photos: 0
  near: {point: [9.9, 5.25], within: 0.3}
