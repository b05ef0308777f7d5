# Driving east the hallway is clear until its end wall (x = 10.45): Obstacle(0.5) stops the robot in front of it.
name: keep going until the wall
tags: [do_until, obstacle, run]
world: office
turns:
  - "keep going until you hit the wall"
  - "that's all"
  - "go"
replies:
  - {turn: 1, match: 'Added step 1: move forward until something is within 0\.5 m\.'}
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
