name: could you show me the code for this
tags: [act_show]
world: office
turns:
  - "go to the hard hats"
  - "if you see the shovel take a photo"
  - "nothing"
  - "could you show me the code for this?"
  - "that's all, thanks"
replies:
  - {turn: 4, match: 'P\(V\(1, do Navigate\("hard hats"\) then 2\)'}
  - {turn: 4, match: 'if Visible\("shovel"\)'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hard hats") then 2),
  V(2, if Visible("shovel") then 3 else 4)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
tasks: []
