name: one and a half becomes two and a half
tags: [act_correct, navigate, move]
world: office
turns:
  - "go to the door"
  - "go forward 1.5 metres"
  - "no, 2.5"
  - "done now"
replies:
  - {turn: 3, match: 'Changed step 2: move forward 1\.5 m → move forward 2\.5 m'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("door") then 2),
  V(2, do Move(2.5, 0, 0, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
