name: first do the lab sweep
tags: [act_use_task, act_save]
world: office
turns:
  - "go to the lab"
  - "turn left"
  - "take a photo"
  - "turn right"
  - "remember this as lab sweep"
  - "first, do the lab sweep"
  - "then go to the kitchen"
  - "that's everything for now"
replies:
  - {turn: 5, match: 'Saved ''lab sweep'''}
  - {turn: 6, match: 'Using your task ''lab sweep'''}
  - {turn: 6, match: 'Added steps 1-4'}
  - {turn: 7, match: 'Added step 5: go to the kitchen\.'}
  - {turn: 8, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Move(0, 0, -1.5708, 0.5, 0.5) then 5)
  ::V(5, do Navigate("kitchen") then 6)
  ::V(6, end)
  ::nil)
tasks: [lab sweep]
