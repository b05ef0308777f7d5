name: corrected turn done two more times
tags: [act_repeat, act_correct, turn]
world: office
turns:
  - "turn left 45 degrees"
  - "make that 90"
  - "now do it two more times"
  - "that's all I wanted"
replies:
  - {turn: 2, match: 'Changed step 1: turn 45° left → turn 90° left'}
  - {turn: 3, match: 'Added steps 2-3: turn 90° left; turn 90° left'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
