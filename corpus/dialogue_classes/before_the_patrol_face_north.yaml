name: before the patrol face north
tags: [reuse, act_use_task, task_as_place]
world: office
turns:
  - "go to the hallway"
  - "go to the office"
  - "save this as patrol"
  - "say starting"
  - "patrol"
  - "before the patrol, face north"
  - "done"
replies:
  - {turn: 5, match: 'Added steps 2-3'}
  - {turn: 6, match: 'Inserted before step 2: face north'}
program: |
  P(V(1, do Say("starting") then 2),
  V(2, do Face(1.5708) then 3)
  ::V(3, do Navigate("hallway") then 4)
  ::V(4, do Navigate("office") then 5)
  ::V(5, end)
  ::nil)
tasks: [patrol]
