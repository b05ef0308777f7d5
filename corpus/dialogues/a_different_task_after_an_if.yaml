name: a different task after an if
tags: [act_restart]
world: office
turns:
  - "if you see the crate, say crate, otherwise turn left"
  - "let's do a different task"
  - "go to the blue cone"
  - "face west"
  - "that's all"
replies:
  - {turn: 2, match: 'Started (over|a new task)'}
  - {turn: 3, match: 'Added step 1: go to the blue cone\.'}
  - {turn: 4, match: 'Added step 2: face west\.'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("blue cone") then 2),
  V(2, do Face(3.1416) then 3)
  ::V(3, end)
  ::nil)
tasks: []
