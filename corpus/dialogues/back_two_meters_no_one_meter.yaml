name: back two meters no one meter
tags: [do, move, selfcorrection]
world: office
turns:
  - "go back two meters, no, one meter"
  - "done"
replies:
  - {turn: 1, match: 'So far: Move 1 m back\.'}
program: |
  P(V(1, do Move(-1, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
