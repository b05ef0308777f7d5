name: could you could you
tags: [noise, turn]
world: office
turns:
  - "could you uh could you turn around"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: turn 180° left \(turn around\)\.'}
program: |
  P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
