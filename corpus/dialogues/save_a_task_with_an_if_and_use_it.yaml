name: save a task with an if and use it
tags: [act_save, act_use_task]
world: office
turns:
  - "go to the kitchen"
  - "if you see the barista, say one latte, otherwise wait 5 seconds"
  - "call this task latte check"
  - "go to the office"
  - "latte check"
  - "that's it"
replies:
  - {turn: 3, match: 'Saved ''latte check'''}
  - {turn: 3, match: 'started a new task'}
  - {turn: 4, match: 'Added step 1: go to the office\.'}
  - {turn: 5, match: 'Using your task ''latte check'''}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Navigate("kitchen") then 3)
  ::V(3, if Visible("barista") then 4 else 5)
  ::V(4, do Say("one latte") then 6)
  ::V(5, do Wait(5) then 6)
  ::V(6, end)
  ::nil)
tasks: [latte check]
