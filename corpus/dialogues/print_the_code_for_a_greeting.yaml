name: print the code for a greeting
tags: [act_show]
world: office
turns:
  - "head to the lab"
  - "say hello lab"
  - "print the code"
  - "done"
replies:
  - {turn: 3, match: 'P\(V\(1, '}
  - {turn: 3, match: 'Say\("hello lab"\)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Say("hello lab") then 3)
  ::V(3, end)
  ::nil)
tasks: []
