name: kitchen check and lab check in one sentence
tags: [reuse, act_use_task, two_tasks]
world: office
turns:
  - "go to the kitchen"
  - "take a photo"
  - "save this as kitchen check"
  - "go to the lab"
  - "turn around"
  - "save this as lab check"
  - "do the kitchen check and then the lab check"
  - "done"
replies:
  - {turn: 3, match: 'Saved ''kitchen check'''}
  - {turn: 6, match: 'Saved ''lab check'''}
  - {turn: 7, match: 'Using your task ''kitchen check'''}
  - {turn: 7, match: 'Using your task ''lab check'''}
  - {turn: 7, match: 'Added steps 1-4'}
  - {turn: 8, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("lab") then 4)
  ::V(4, do Move(0, 0, 3.1416, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
tasks: [kitchen check, lab check]
