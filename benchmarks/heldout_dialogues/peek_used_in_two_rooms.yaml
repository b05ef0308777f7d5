name: peek used in two rooms
tags: [act_instruction, act_save, act_use_task, act_finish]
world: office
turns:
  - "turn left"
  - "take a photo"
  - "turn right"
  - "save as peek"
  - "go to the lab"
  - "do peek"
  - "go to the kitchen"
  - "do peek"
  - "finished"
replies:
  - {turn: 4, match: 'Saved ''peek'''}
  - {turn: 5, match: 'Added step 1'}
  - {turn: 6, match: 'Using your task ''peek'''}
  - {turn: 7, match: 'Added step 5'}
  - {turn: 8, match: 'Using your task ''peek'''}
  - {turn: 9, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Move(0, 0, -1.5708, 0.5, 0.5) then 5)
  ::V(5, do Navigate("kitchen") then 6)
  ::V(6, do Move(0, 0, 1.5708, 0.5, 0.5) then 7)
  ::V(7, do Photo() then 8)
  ::V(8, do Move(0, 0, -1.5708, 0.5, 0.5) then 9)
  ::V(9, end)
  ::nil)
tasks: [peek]
