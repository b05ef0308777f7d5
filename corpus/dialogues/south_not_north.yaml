name: south not north
tags: [act_correct, face, move]
world: office
turns:
  - "face north"
  - "sorry, south not north"
  - "move forward 3 metres"
  - "ok, that's the whole task"
replies:
  - {turn: 2, match: 'Changed step 1: face north → face south'}
  - {turn: 3, match: 'Added step 2: move forward 3 m'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Face(-1.5708) then 2),
  V(2, do Move(3, 0, 0, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
