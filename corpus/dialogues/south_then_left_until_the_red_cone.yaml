# Facing south the cone is out of view; turning left (counter-clockwise) brings it in.
name: south then left until the red cone
tags: [do_until, visible, face, turn, run]
world: office
turns:
  - "face south"
  - "then turn left until you see the red cone"
  - "done"
  - "go"
replies:
  - {turn: 2, match: 'Added step 2: turn left until I see the red cone\.'}
program: |
  P(V(1, do Face(-1.5708) then 2),
  V(2, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("red cone") then 3)
  ::V(3, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 3
  said: []
  photos: 0
  near: {point: [1.5, 5.25], within: 0.2}
