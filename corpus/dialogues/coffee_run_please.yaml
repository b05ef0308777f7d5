name: coffee run please
tags: [act_use_task, act_save]
world: office
turns:
  - "go to the coffee machine"
  - "wait 5 seconds"
  - "go to the office"
  - "say your coffee is here"
  - "let's name it coffee run"
  - "coffee run please"
  - "then go to the charging dock"
  - "done"
replies:
  - {turn: 5, match: 'Saved ''coffee run'''}
  - {turn: 6, match: 'Using your task ''coffee run'''}
  - {turn: 6, match: 'Added steps 1-4'}
  - {turn: 7, match: 'Added step 5: go to the charging dock\.'}
  - {turn: 8, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("coffee machine") then 2),
  V(2, do Wait(5) then 3)
  ::V(3, do Navigate("office") then 4)
  ::V(4, do Say("your coffee is here") then 5)
  ::V(5, do Navigate("charging dock") then 6)
  ::V(6, end)
  ::nil)
tasks: [coffee run]
