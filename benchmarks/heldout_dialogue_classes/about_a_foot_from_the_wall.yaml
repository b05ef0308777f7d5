name: about a foot from the wall
tags: [reading, do_until, obstacle, feet]
world: office
turns:
  - "go forward until you're about a foot from the wall"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward until something is within 0\.3'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.3048) then 2),
  V(2, end)
  ::nil)
