name: a task made of saved tasks
tags: [act_use_task, act_save]
world: office
turns:
  - "go to the kitchen"
  - "take a photo"
  - "save this as first stop"
  - "go to the lab"
  - "take a photo"
  - "save this as second stop"
  - "first stop"
  - "then second stop"
  - "save this as both stops"
  - "go to the office"
  - "do both stops"
  - "that's all"
replies:
  - {turn: 3, match: 'Saved ''first stop'''}
  - {turn: 6, match: 'Saved ''second stop'''}
  - {turn: 7, match: 'Using your task ''first stop'''}
  - {turn: 8, match: 'Using your task ''second stop'''}
  - {turn: 9, match: 'Saved ''both stops'''}
  - {turn: 11, match: 'Using your task ''both stops'''}
  - {turn: 11, match: 'Added steps 2-5'}
  - {turn: 12, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Navigate("kitchen") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Navigate("lab") then 5)
  ::V(5, do Photo() then 6)
  ::V(6, end)
  ::nil)
tasks: [first stop, second stop, both stops]
