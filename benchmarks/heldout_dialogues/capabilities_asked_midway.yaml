name: capabilities asked midway
tags: [act_instruction, act_help, act_finish]
world: office
turns:
  - "go to the lab"
  - "um what else can you do"
  - "ok then say hello lab"
  - "done"
replies:
  - {turn: 2, match: 'I can move, turn'}
  - {turn: 3, match: 'Added step 2'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Say("hello lab") then 3)
  ::V(3, end)
  ::nil)
