name: rounds saved and reused
tags: [act_instruction, act_save, act_use_task, act_finish]
world: office
turns:
  - "go to the kitchen"
  - "say anyone want coffee"
  - "save this as rounds"
  - "go to the office"
  - "now do rounds"
  - "then wait 5 seconds"
  - "that's all"
replies:
  - {turn: 3, match: 'Saved ''rounds'''}
  - {turn: 4, match: 'Added step 1'}
  - {turn: 5, match: 'Using your task ''rounds'''}
  - {turn: 6, match: 'Added step 4'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Navigate("kitchen") then 3)
  ::V(3, do Say("anyone want coffee") then 4)
  ::V(4, do Wait(5) then 5)
  ::V(5, end)
  ::nil)
tasks: [rounds]
