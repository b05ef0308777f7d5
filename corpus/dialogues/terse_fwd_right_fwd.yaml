name: terse fwd right fwd
tags: [act_instruction, move, turn]
world: office
turns:
  - "fwd 2m"
  - "turn right"
  - "fwd 1m"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward 2 m'}
  - {turn: 2, match: 'Added step 2: turn 90° right'}
  - {turn: 3, match: 'Added step 3: move forward 1 m'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
