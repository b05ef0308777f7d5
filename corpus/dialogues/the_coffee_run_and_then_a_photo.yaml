name: the coffee run and then a photo
tags: [act_use_task, act_save]
world: office
turns:
  - "go to the coffee machine"
  - "say two coffees"
  - "save this as coffee run"
  - "go to the hallway"
  - "then do the coffee run and then take a photo"
  - "that's all"
replies:
  - {turn: 3, match: 'Saved ''coffee run'''}
  - {turn: 5, match: 'Using your task ''coffee run'''}
  - {turn: 5, match: 'take a photo'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Navigate("coffee machine") then 3)
  ::V(3, do Say("two coffees") then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
tasks: [coffee run]
