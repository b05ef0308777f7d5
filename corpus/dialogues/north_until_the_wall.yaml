name: north until the wall
tags: [run, face, do_until, obstacle]
world: office
turns:
  - "face north"
  - "and go forward until you hit the wall"
  - "done"
  - "go"
program: |
  P(V(1, do Face(1.5708) then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 3)
  ::V(3, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 3
  said: []
  photos: 0
  near: {point: [1.5, 5.95], within: 0.3}
