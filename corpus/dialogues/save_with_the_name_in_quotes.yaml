name: save with the name in quotes
tags: [act_save, act_use_task]
world: office
turns:
  - "go to the lab"
  - "face north"
  - "take a photo"
  - "save this as 'north shot'"
  - "go to the office"
  - "north shot"
  - "that's all"
replies:
  - {turn: 4, match: 'Saved ''north shot'''}
  - {turn: 4, match: 'started a new task'}
  - {turn: 6, match: 'Using your task ''north shot'''}
  - {turn: 6, match: 'Added steps 2-4'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Navigate("lab") then 3)
  ::V(3, do Face(1.5708) then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
tasks: [north shot]
