name: turn right twice
tags: [do, turn]
world: office
turns:
  - "turn right twice"
  - "done"
replies:
  - {turn: 1, match: 'Added steps 1\-2: turn 90° right; turn 90° right\.'}
program: |
  P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
