name: shuffle and peek then shuffle again
tags: [reuse, act_use_task, two_tasks]
world: office
turns:
  - "move right 1 metre"
  - "save this as shuffle"
  - "turn left"
  - "take a photo"
  - "save this as peek"
  - "shuffle and peek"
  - "then shuffle again"
  - "done"
replies:
  - {turn: 6, match: 'Using your task ''shuffle'''}
  - {turn: 6, match: 'Using your task ''peek'''}
  - {turn: 6, match: 'Added steps 1-3'}
  - {turn: 7, match: 'Using your task ''shuffle'''}
  - {turn: 7, match: 'Added step 4'}
program: |
  P(V(1, do Move(0, -1, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Move(0, -1, 0, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
tasks: [shuffle, peek]
