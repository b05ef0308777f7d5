name: picture of the red cone if seen
tags: [if, visible, photo, turn, run]
world: office
turns:
  - "if you see the red cone take a picture, otherwise turn around"
  - "done"
  - "go"
program: |
  P(V(1, if Visible("red cone") then 2 else 3),
  V(2, do Photo() then 4)
  ::V(3, do Move(0, 0, 3.1416, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 4
  said: []
  photos: 1
