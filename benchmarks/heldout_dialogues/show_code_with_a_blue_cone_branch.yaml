name: show code with a blue cone branch
tags: [act_instruction, act_show, act_finish]
world: office
turns:
  - "if you see the blue cone turn left otherwise turn right"
  - "move forward 1 meter"
  - "can i see the code?"
  - "done"
replies:
  - {turn: 3, match: 'P\(V\(1, if Visible\("blue cone"\)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, if Visible("blue cone") then 2 else 3),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
  ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
  ::V(4, do Move(1, 0, 0, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
