name: spin
tags: [do, turn]
world: office
turns:
  - "spin"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: turn 360° left\.'}
program: |
  P(V(1, do Move(0, 0, 6.2832, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
