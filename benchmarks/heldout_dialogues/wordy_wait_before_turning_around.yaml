name: wordy wait before turning around
tags: [act_instruction, act_insert, act_finish]
world: office
turns:
  - "face north"
  - "drive forward six feet"
  - "turn around"
  - "what i'd like is for you to also wait 2 seconds right before you turn around"
  - "ok that's everything"
replies:
  - {turn: 2, match: 'move forward 1\.83 m'}
  - {turn: 4, match: 'Inserted before step 3'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Face(1.5708) then 2),
  V(2, do Move(1.8288, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Wait(2) then 4)
  ::V(4, do Move(0, 0, 3.1416, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
