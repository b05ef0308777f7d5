name: start over after a wrong turn
tags: [act_instruction, act_restart, act_finish]
world: office
turns:
  - "go to the kitchen"
  - "turn right"
  - "ugh, let's start over"
  - "go to the lab"
  - "take a picture"
  - "thats it"
replies:
  - {turn: 3, match: 'Started over'}
  - {turn: 4, match: 'Added step 1'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
