name: that is the whole task politely
tags: [act_finish]
world: office
turns:
  - "please go to the water bottle"
  - "please take a picture"
  - "please face north"
  - "that's the whole task, thank you"
replies:
  - {turn: 1, match: 'Added step 1: go to the water bottle\.'}
  - {turn: 3, match: 'Added step 3: face north\.'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("water bottle") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Face(1.5708) then 4)
  ::V(4, end)
  ::nil)
tasks: []
