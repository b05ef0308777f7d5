name: show the lab program
tags: [act_instruction, act_show, act_finish]
world: office
turns:
  - "go to the lab"
  - "take a photo"
  - "show me the program"
  - "ok thats it"
replies:
  - {turn: 3, match: 'P\(V\(1, do Navigate\("lab"\)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
