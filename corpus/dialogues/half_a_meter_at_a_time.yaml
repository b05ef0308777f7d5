name: half a meter at a time
tags: [while, obstacle, move, run]
world: office
turns:
  - "while there's nothing in front of you, go forward half a meter"
  - "done"
  - "go"
program: |
  P(V(1, if Obstacle(0.5) then 3 else 2),
  V(2, do Move(0.5, 0, 0, 0.5, 0.5) then 1)
  ::V(3, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 3
  said: []
  photos: 0
  near: {point: [9.9, 5.25], within: 0.4}
