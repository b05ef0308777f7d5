name: drive a square
tags: [do, move, turn, run]
world: office
turns:
  - "go forward a meter then turn left, and repeat that four times"
  - "done"
  - "go"
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 4)
  ::V(4, do Move(0, 0, 1.5708, 0.5, 0.5) then 5)
  ::V(5, do Move(1, 0, 0, 0.5, 0.5) then 6)
  ::V(6, do Move(0, 0, 1.5708, 0.5, 0.5) then 7)
  ::V(7, do Move(1, 0, 0, 0.5, 0.5) then 8)
  ::V(8, do Move(0, 0, 1.5708, 0.5, 0.5) then 9)
  ::V(9, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 9
  near: {point: [1.5, 5.25], within: 0.3}
