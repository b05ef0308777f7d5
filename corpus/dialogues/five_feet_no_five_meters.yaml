name: five feet no five meters
tags: [selfcorrection, move, feet_degrees]
world: office
turns:
  - "go forward five feet, no, five meters"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward 5 m\.'}
program: |
  P(V(1, do Move(5, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
