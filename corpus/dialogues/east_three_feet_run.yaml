name: east three feet run
tags: [run, face, move, feet_degrees]
world: office
turns:
  - "go east three feet"
  - "done"
  - "go"
program: |
  P(V(1, do Face(0) then 2),
  V(2, do Move(0.9144, 0, 0, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 3
  said: []
  photos: 0
  near: {point: [2.41, 5.25], within: 0.1}
