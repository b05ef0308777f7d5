name: display the program after feet
tags: [act_show]
world: office
turns:
  - "go forward 3 feet"
  - "display the program"
  - "that's all"
replies:
  - {turn: 2, match: 'P\(V\(1, do Move\(0\.9144, 0, 0, 0\.5, 0\.5\) then 2\)'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0.9144, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
tasks: []
