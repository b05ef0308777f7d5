name: east corrected to west then forward
tags: [act_instruction, act_correct, act_finish]
world: office
turns:
  - "face east"
  - "uh no, west"
  - "move forward 1.5 metres"
  - "ok that will do"
replies:
  - {turn: 2, match: 'Changed step 1'}
  - {turn: 3, match: 'Added step 2: move forward 1\.5 m'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Face(3.1416) then 2),
  V(2, do Move(1.5, 0, 0, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
