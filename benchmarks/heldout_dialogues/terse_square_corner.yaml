name: terse square corner
tags: [act_instruction, act_finish]
world: office
turns:
  - "fwd 2m"
  - "turn right 90"
  - "fwd 1m"
  - "pic"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1'}
  - {turn: 2, match: 'Added step 2: turn 90° right'}
  - {turn: 3, match: 'Added step 3'}
  - {turn: 4, match: 'Added step 4: take a photo'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
