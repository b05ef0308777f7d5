name: back two meters no one meter
tags: [do, move, selfcorrection]
world: office
turns:
  - "go back two meters, no, one meter"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move back 1 m\.'}
program: |
  P(V(1, do Move(-1, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
