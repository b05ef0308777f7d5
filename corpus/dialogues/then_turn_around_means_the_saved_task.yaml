name: then turn around means the saved task
tags: [act_use_task, act_save]
world: office
turns:
  - "turn right"
  - "turn right"
  - "say turned"
  - "call this task turn around"
  - "go to the kitchen"
  - "take a photo"
  - "then turn around"
  - "that's everything"
replies:
  - {turn: 4, match: 'Saved ''turn around'''}
  - {turn: 7, match: 'Using your task ''turn around'''}
  - {turn: 7, match: '^(?![\s\S]*180)'}
  - {turn: 8, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
  ::V(4, do Move(0, 0, -1.5708, 0.5, 0.5) then 5)
  ::V(5, do Say("turned") then 6)
  ::V(6, end)
  ::nil)
tasks: [turn around]
