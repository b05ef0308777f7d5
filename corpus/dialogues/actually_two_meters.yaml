name: actually two meters
tags: [make_it, correction, move]
world: office
turns:
  - "back up one meter"
  - "actually two meters"
  - "done"
replies:
  - {turn: 2, match: 'Changed step 1: move back 1 m → move back 2 m\.'}
program: |
  P(V(1, do Move(-2, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
