name: left no right in the second step
tags: [selfcorrection, move, turn]
world: office
turns:
  - "drive forward two meters and then turn left, no, right"
  - "done"
replies:
  - {turn: 1, match: 'Added steps 1\-2: move forward 2 m; turn 90° right\.'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
