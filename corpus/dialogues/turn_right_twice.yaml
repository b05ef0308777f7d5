name: turn right twice
tags: [do, turn]
world: office
turns:
  - "turn right twice"
  - "done"
replies:
  - {turn: 1, match: 'So far: Turn 90° right; Turn 90° right\.'}
program: |
  P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
