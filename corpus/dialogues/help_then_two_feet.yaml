name: help then two feet
tags: [act_help, move]
world: office
turns:
  - "help"
  - "go forward 2 feet"
  - "then go forward 1 metre"
  - "done, that's the whole thing"
replies:
  - {turn: 1, match: 'I can move, turn'}
  - {turn: 2, match: 'Added step 1: move forward 0\.61 m'}
  - {turn: 3, match: 'Added step 2: move forward 1 m'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0.6096, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
