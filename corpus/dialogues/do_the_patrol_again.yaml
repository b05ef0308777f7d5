name: do the patrol again
tags: [act_use_task, act_save]
world: office
turns:
  - "go to the red cone"
  - "go to the hallway"
  - "take a photo"
  - "save this as patrol"
  - "go to the office"
  - "do the patrol again"
  - "that's all"
replies:
  - {turn: 4, match: 'Saved ''patrol'''}
  - {turn: 5, match: 'Added step 1: go to the office\.'}
  - {turn: 6, match: 'Using your task ''patrol'''}
  - {turn: 6, match: 'Added steps 2-4'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Navigate("red cone") then 3)
  ::V(3, do Navigate("hallway") then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
tasks: [patrol]
