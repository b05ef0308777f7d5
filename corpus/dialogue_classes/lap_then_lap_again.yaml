name: lap then lap again
tags: [reuse, act_use_task, twice]
world: office
turns:
  - "go to the kitchen"
  - "go to the office"
  - "save this as lap"
  - "lap"
  - "say halfway"
  - "then lap again"
  - "done"
replies:
  - {turn: 4, match: 'Using your task ''lap'''}
  - {turn: 5, match: 'Added step 3: say "halfway"'}
  - {turn: 6, match: 'Using your task ''lap'''}
  - {turn: 6, match: 'Added steps 4-5'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Navigate("office") then 3)
  ::V(3, do Say("halfway") then 4)
  ::V(4, do Navigate("kitchen") then 5)
  ::V(5, do Navigate("office") then 6)
  ::V(6, end)
  ::nil)
tasks: [lap]
