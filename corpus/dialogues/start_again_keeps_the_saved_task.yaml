name: start again keeps the saved task
tags: [act_restart, act_save, act_use_task]
world: office
turns:
  - "go to the lab"
  - "take a photo"
  - "save this as quick look"
  - "go to the kitchen"
  - "say lunch is ready"
  - "no, forget it, let's start again"
  - "go to the hallway"
  - "then quick look"
  - "that's everything"
replies:
  - {turn: 3, match: 'Saved ''quick look'''}
  - {turn: 3, match: 'started a new task'}
  - {turn: 6, match: 'Started (over|a new task)'}
  - {turn: 7, match: 'Added step 1: go to the hallway\.'}
  - {turn: 8, match: 'Using your task ''quick look'''}
  - {turn: 8, match: 'Added steps 2-3'}
  - {turn: 9, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Navigate("lab") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
tasks: [quick look]
