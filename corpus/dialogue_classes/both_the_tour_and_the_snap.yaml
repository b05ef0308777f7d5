name: both the tour and the snap
tags: [reuse, act_use_task, two_tasks]
world: office
turns:
  - "go to the kitchen"
  - "go to the lab"
  - "save this as tour"
  - "turn around"
  - "take a photo"
  - "save this as snap"
  - "do both the tour and the snap"
  - "done"
replies:
  - {turn: 7, match: 'Using your task ''tour'''}
  - {turn: 7, match: 'Using your task ''snap'''}
  - {turn: 7, match: 'Added steps 1-4'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Navigate("lab") then 3)
  ::V(3, do Move(0, 0, 3.1416, 0.5, 0.5) then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
tasks: [tour, snap]
