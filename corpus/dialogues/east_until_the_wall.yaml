name: east until the wall
tags: [face, do_until, obstacle, run]
world: office
turns:
  - "go east until you hit the wall"
  - "done"
  - "go"
replies:
  - {turn: 1, match: 'Added steps 1\-2: face east; move forward until something is within 0\.5 m\.'}
program: |
  P(V(1, do Face(0) then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 3)
  ::V(3, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 3
  near: {point: [9.9, 5.25], within: 0.3}
