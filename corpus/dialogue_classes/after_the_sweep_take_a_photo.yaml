name: after the sweep take a photo
tags: [reuse, act_use_task, task_as_place]
world: office
turns:
  - "go to the lab"
  - "go to the hallway"
  - "save this as sweep"
  - "sweep"
  - "go to the office"
  - "after the sweep, take a photo"
  - "done"
replies:
  - {turn: 4, match: 'Using your task ''sweep'''}
  - {turn: 6, match: 'Inserted after step 2: take a photo'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Navigate("hallway") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Navigate("office") then 5)
  ::V(5, end)
  ::nil)
tasks: [sweep]
