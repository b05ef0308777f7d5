name: stop if you see the crate
tags: [if, visible, end, turn, photo, run]
world: office
turns:
  - "if you see the crate stop, otherwise turn left ninety degrees and take a picture"
  - "done"
  - "go"
program: |
  P(V(1, if Visible("crate") then 2 else 3),
  V(2, end)
  ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 5
  said: []
  photos: 1
