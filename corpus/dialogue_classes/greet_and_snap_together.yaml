name: greet and snap together
tags: [reuse, act_use_task, two_tasks, terse]
world: office
turns:
  - "say hello"
  - "save this as greet"
  - "take a photo"
  - "save this as snap"
  - "go to the kitchen"
  - "greet and snap"
  - "done"
replies:
  - {turn: 6, match: 'Using your task ''greet'''}
  - {turn: 6, match: 'Using your task ''snap'''}
  - {turn: 6, match: 'Added steps 2-3'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Say("hello") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
tasks: [greet, snap]
