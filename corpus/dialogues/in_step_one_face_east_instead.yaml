name: in step one face east instead
tags: [act_replace, face, terse]
world: office
turns:
  - "face west"
  - "move forward 3 metres"
  - "say here"
  - "in step 1 face east instead"
  - "end of task"
replies:
  - {turn: 4, match: '(Replaced|Changed) step 1: face west → face east'}
program: |
  P(V(1, do Face(0) then 2),
  V(2, do Move(3, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Say("here") then 4)
  ::V(4, end)
  ::nil)
