name: show the program with an otherwise
tags: [act_show]
world: office
turns:
  - "if you see the red cone, say cone, otherwise turn right"
  - "take a photo"
  - "show the program please"
  - "that's all"
replies:
  - {turn: 3, match: 'P\(V\(1, if Visible\("red cone"\) then 2 else '}
  - {turn: 3, match: 'Move\(0, 0, -1\.5708, 0\.5, 0\.5\)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, if Visible("red cone") then 2 else 3),
  V(2, do Say("cone") then 4)
  ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
tasks: []
