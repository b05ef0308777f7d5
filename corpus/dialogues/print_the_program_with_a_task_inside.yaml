name: print the program with a task inside
tags: [act_show, act_save, act_use_task]
world: office
turns:
  - "go to the hallway"
  - "take a photo"
  - "save this as sweep"
  - "go to the lab"
  - "then sweep"
  - "print the program"
  - "that's everything"
replies:
  - {turn: 3, match: 'Saved ''sweep'''}
  - {turn: 5, match: 'Using your task ''sweep'''}
  - {turn: 6, match: 'P\(V\(1, do Navigate\("lab"\) then 2\)'}
  - {turn: 6, match: 'Navigate\("hallway"\)'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Navigate("hallway") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
tasks: [sweep]
