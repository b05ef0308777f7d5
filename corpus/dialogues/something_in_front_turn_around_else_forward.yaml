name: something in front turn around else forward
tags: [if, obstacle, turn, move, run]
world: office
turns:
  - "if there's something in front of you turn around, else go forward two meters"
  - "done"
  - "go"
program: |
  P(V(1, if Obstacle(0.5) then 2 else 3),
  V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 4)
  ::V(3, do Move(2, 0, 0, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 4
  said: []
  photos: 0
  near: {point: [3.5, 5.25], within: 0.2}
