name: turn around as a saved task
tags: [act_use_task, act_save]
world: office
turns:
  - "turn left"
  - "wait 1 second"
  - "turn left"
  - "save this as turn around"
  - "go to the lab"
  - "turn around"
  - "that's all"
replies:
  - {turn: 4, match: 'Saved ''turn around'''}
  - {turn: 6, match: 'Using your task ''turn around'''}
  - {turn: 6, match: 'Added steps 2-4'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Wait(1) then 4)
  ::V(4, do Move(0, 0, 1.5708, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
tasks: [turn around]
