name: turn around slowly
tags: [do, turn]
world: office
turns:
  - "turn around slowly"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: turn 180° left \(turn around\)\.'}
program: |
  P(V(1, do Move(0, 0, 3.1416, 0.2, 0.2) then 2),
  V(2, end)
  ::nil)
