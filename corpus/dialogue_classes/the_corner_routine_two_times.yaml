name: the corner routine two times
tags: [reuse, act_use_task, twice, polite]
world: office
turns:
  - "go forward 2 metres"
  - "turn right"
  - "save this as corner routine"
  - "face north"
  - "could you do the corner routine two times"
  - "done"
replies:
  - {turn: 5, match: 'Using your task ''corner routine'''}
  - {turn: 5, match: 'Added steps 2-5'}
program: |
  P(V(1, do Face(1.5708) then 2),
  V(2, do Move(2, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
  ::V(4, do Move(2, 0, 0, 0.5, 0.5) then 5)
  ::V(5, do Move(0, 0, -1.5708, 0.5, 0.5) then 6)
  ::V(6, end)
  ::nil)
tasks: [corner routine]
