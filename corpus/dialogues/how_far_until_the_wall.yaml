name: how far until the wall
tags: [hole_distance, move, do_until, obstacle, run]
world: office
turns:
  - "go forward"
  - "until you hit the wall"
  - "that's all"
  - "go"
replies:
  - {turn: 1, match: 'How far should I move forward, or until what\?'}
  - {turn: 2, match: 'Step 1 is now: move forward until something is within 0\.5 m\.'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
  V(2, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 2
  said: []
  photos: 0
  near: {point: [9.9, 5.25], within: 0.3}
