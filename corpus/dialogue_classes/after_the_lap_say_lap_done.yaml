name: after the lap say lap done
tags: [reuse, act_use_task, task_as_place]
world: office
turns:
  - "go to the lab"
  - "go to the kitchen"
  - "save this as lap"
  - "lap"
  - "go to the office"
  - "after the lap, say lap over"
  - "done"
replies:
  - {turn: 4, match: 'Using your task ''lap'''}
  - {turn: 6, match: 'Inserted after step 2: say "lap over"'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Navigate("kitchen") then 3)
  ::V(3, do Say("lap over") then 4)
  ::V(4, do Navigate("office") then 5)
  ::V(5, end)
  ::nil)
tasks: [lap]
