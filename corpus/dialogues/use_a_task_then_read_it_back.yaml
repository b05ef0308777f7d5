name: use a task then read it back
tags: [act_use_task, act_save, act_readback]
world: office
turns:
  - "go to the storeroom"
  - "say stock check"
  - "call this task stock check"
  - "go to the office"
  - "do the stock check"
  - "what's the plan"
  - "done"
replies:
  - {turn: 3, match: 'Saved ''stock check'''}
  - {turn: 5, match: 'Using your task ''stock check'''}
  - {turn: 6, match: '1\. Go to the office\.'}
  - {turn: 6, match: '2\. Go to the storeroom\.'}
  - {turn: 6, match: '3\. Say "stock check"\.'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Navigate("storeroom") then 3)
  ::V(3, do Say("stock check") then 4)
  ::V(4, end)
  ::nil)
tasks: [stock check]
