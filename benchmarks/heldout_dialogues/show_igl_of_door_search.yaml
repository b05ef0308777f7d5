name: show igl of door search
tags: [act_instruction, act_show, act_finish]
world: office
turns:
  - "face north"
  - "drive forward until you see the door"
  - "let me see the igl please"
  - "thanks that's all"
replies:
  - {turn: 3, match: 'P\(V\(1, do Face\(1\.5708\)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Face(1.5708) then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) until Visible("door") then 3)
  ::V(3, end)
  ::nil)
