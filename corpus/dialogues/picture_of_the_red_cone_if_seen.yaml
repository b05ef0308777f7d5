name: picture of the red cone if seen
tags: [if, visible, photo, turn, run]
world: office
turns:
  - "if you see the red cone take a picture, otherwise turn around"
  - "done"
  - "go"
program: |
  P(V(1, if Visible("red cone") then 2 else 4),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::V(4, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 3
  said: []
  photos: 1
