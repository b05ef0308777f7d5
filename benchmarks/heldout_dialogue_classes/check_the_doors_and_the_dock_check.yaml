name: check the doors and the dock check
tags: [reuse, act_use_task, two_tasks]
world: office
turns:
  - "go to the kitchen door"
  - "go to the lab door"
  - "save this as doors"
  - "go to the charging dock"
  - "say charged"
  - "save this as dock check"
  - "go to the hallway"
  - "then doors and dock check"
  - "done"
replies:
  - {turn: 8, match: 'Using your task ''doors'''}
  - {turn: 8, match: 'Using your task ''dock check'''}
  - {turn: 8, match: 'Added steps 2-5'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Navigate("kitchen door") then 3)
  ::V(3, do Navigate("lab door") then 4)
  ::V(4, do Navigate("charging dock") then 5)
  ::V(5, do Say("charged") then 6)
  ::V(6, end)
  ::nil)
tasks: [doors, dock check]
