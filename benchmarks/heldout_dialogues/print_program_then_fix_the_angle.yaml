name: print program then fix the angle
tags: [act_instruction, act_show, act_correct, act_finish]
world: office
turns:
  - "wait 2 seconds"
  - "say ready"
  - "print the program"
  - "then turn left 60 degrees"
  - "no 30"
  - "finished"
replies:
  - {turn: 3, match: 'P\(V\(1, do Wait\(2\)'}
  - {turn: 4, match: 'Added step 3'}
  - {turn: 5, match: 'Changed step 3'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Wait(2) then 2),
  V(2, do Say("ready") then 3)
  ::V(3, do Move(0, 0, 0.5236, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
