name: two photos in a run
tags: [run, photo, turn]
world: office
turns:
  - "take a picture"
  - "turn around"
  - "take another picture"
  - "done"
  - "go"
program: |
  P(V(1, do Photo() then 2),
  V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 4
  said: []
  photos: 2
