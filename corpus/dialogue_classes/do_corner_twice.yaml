name: do corner twice
tags: [reuse, act_use_task, twice]
world: office
turns:
  - "go forward one metre"
  - "turn left"
  - "save this as corner"
  - "do corner twice"
  - "done"
replies:
  - {turn: 3, match: 'Saved ''corner'''}
  - {turn: 4, match: 'Using your task ''corner'''}
  - {turn: 4, match: 'Added steps 1-4'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 4)
  ::V(4, do Move(0, 0, 1.5708, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
tasks: [corner]
