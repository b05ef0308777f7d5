name: turn left three times
tags: [do, turn, numbers]
world: office
turns:
  - "turn left ninety degrees. repeat that three times."
  - "done"
replies:
  - {turn: 1, match: 'Added steps 1\-3: turn 90° left; turn 90° left; turn 90° left\.'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
