name: do the lap three times
tags: [reuse, act_use_task, repeat]
world: office
turns:
  - "go to the lab"
  - "go to the hallway"
  - "save this as lap"
  - "do the lap three times"
  - "done"
replies:
  - {turn: 4, match: 'Using your task ''lap'''}
  - {turn: 4, match: 'Added steps 1-6'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Navigate("hallway") then 3)
  ::V(3, do Navigate("lab") then 4)
  ::V(4, do Navigate("hallway") then 5)
  ::V(5, do Navigate("lab") then 6)
  ::V(6, do Navigate("hallway") then 7)
  ::V(7, end)
  ::nil)
tasks: [lap]
