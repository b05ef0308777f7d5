name: first the kitchen run then the dock run
tags: [reuse, act_use_task, two_tasks, fillers]
world: office
turns:
  - "go to the kitchen"
  - "say coffee time"
  - "save this as kitchen run"
  - "go to the charging dock"
  - "wait 30 seconds"
  - "save this as dock run"
  - "okay so first the kitchen run, then the dock run"
  - "that's all"
replies:
  - {turn: 7, match: 'Using your task ''kitchen run'''}
  - {turn: 7, match: 'Using your task ''dock run'''}
  - {turn: 7, match: 'Added steps 1-4'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Say("coffee time") then 3)
  ::V(3, do Navigate("charging dock") then 4)
  ::V(4, do Wait(30) then 5)
  ::V(5, end)
  ::nil)
tasks: [kitchen run, dock run]
