name: save as shuttle and run it twice
tags: [act_save, act_use_task]
world: office
turns:
  - "go to the lab"
  - "wait 1 second"
  - "go to the kitchen"
  - "save as shuttle"
  - "shuttle"
  - "shuttle"
  - "done"
replies:
  - {turn: 4, match: 'Saved ''shuttle'''}
  - {turn: 4, match: 'started a new task'}
  - {turn: 5, match: 'Using your task ''shuttle'''}
  - {turn: 5, match: 'Added steps 1-3'}
  - {turn: 6, match: 'Using your task ''shuttle'''}
  - {turn: 6, match: 'Added steps 4-6'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Wait(1) then 3)
  ::V(3, do Navigate("kitchen") then 4)
  ::V(4, do Navigate("lab") then 5)
  ::V(5, do Wait(1) then 6)
  ::V(6, do Navigate("kitchen") then 7)
  ::V(7, end)
  ::nil)
tasks: [shuttle]
