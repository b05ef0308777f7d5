name: no i meant left
tags: [correction, turn]
world: office
turns:
  - "turn right"
  - "no, I meant left"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: turn 90° right\.'}
  - {turn: 2, match: 'Changed step 1: turn 90° right → turn 90° left\.'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
