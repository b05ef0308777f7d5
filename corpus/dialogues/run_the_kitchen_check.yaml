name: run the kitchen check
tags: [act_use_task, act_save]
world: office
turns:
  - "go to the kitchen"
  - "if you see the water bottle, take a photo, otherwise say all clear"
  - "save this as kitchen check"
  - "go to the lab"
  - "run the kitchen check"
  - "that's everything"
replies:
  - {turn: 3, match: 'Saved ''kitchen check'''}
  - {turn: 5, match: 'Using your task ''kitchen check'''}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Navigate("kitchen") then 3)
  ::V(3, if Visible("water bottle") then 4 else 5)
  ::V(4, do Photo() then 6)
  ::V(5, do Say("all clear") then 6)
  ::V(6, end)
  ::nil)
tasks: [kitchen check]
