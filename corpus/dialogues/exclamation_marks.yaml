name: exclamation marks
tags: [bad_input, turn]
world: office
turns:
  - "turn left!!!"
  - "done!"
replies:
  - {turn: 2, match: 'Done: that is the whole task \(1 step\)\.'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
