name: which hello to move
tags: [act_instruction, act_ask, act_move, act_finish]
world: office
turns:
  - "say hello"
  - "go to the hallway"
  - "say hello"
  - "go to the lab"
  - "move the hello to the end"
  - "step 1"
  - "finished"
replies:
  - {turn: 5, match: 'Do you mean step 1 \(say "hello"\) or step 3 \(say "hello"\)'}
  - {turn: 6, match: 'Moved step 1'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Say("hello") then 3)
  ::V(3, do Navigate("lab") then 4)
  ::V(4, do Say("hello") then 5)
  ::V(5, end)
  ::nil)
