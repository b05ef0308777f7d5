name: show me the program for a kitchen photo
tags: [act_show]
world: office
turns:
  - "go to the kitchen"
  - "take a photo"
  - "show me the program"
  - "that's all"
replies:
  - {turn: 3, match: 'P\(V\(1, do Navigate\("kitchen"\) then 2\)'}
  - {turn: 3, match: 'Photo\(\)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
tasks: []
