name: begin again after a photo
tags: [act_restart]
world: office
turns:
  - "go to the kitchen"
  - "take a photo"
  - "ok let's begin again"
  - "head to the lab"
  - "say hello"
  - "that's it"
replies:
  - {turn: 3, match: 'Started (over|a new task)'}
  - {turn: 4, match: 'Added step 1: go to the lab\.'}
  - {turn: 5, match: 'Added step 2: say "hello"\.'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Say("hello") then 3)
  ::V(3, end)
  ::nil)
tasks: []
