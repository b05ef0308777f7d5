name: after that do the mail round
tags: [act_use_task, act_save]
world: office
turns:
  - "go to the office"
  - "take a photo"
  - "go to the storeroom"
  - "save this as mail round"
  - "go to the kitchen"
  - "after that, do the mail round"
  - "that's everything"
replies:
  - {turn: 4, match: 'Saved ''mail round'''}
  - {turn: 6, match: 'Using your task ''mail round'''}
  - {turn: 6, match: 'Added steps 2-4'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Navigate("office") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Navigate("storeroom") then 5)
  ::V(5, end)
  ::nil)
tasks: [mail round]
