name: back up two feet
tags: [do, move, feet_degrees, end]
world: office
turns:
  - "back up two feet"
  - "that's all"
replies:
  - {turn: 1, match: 'Added step 1: move back 0\.61 m\.'}
program: |
  P(V(1, do Move(-0.6096, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
