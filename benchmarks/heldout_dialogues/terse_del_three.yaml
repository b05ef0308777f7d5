name: terse del three
tags: [act_instruction, act_delete, act_finish]
world: office
turns:
  - "fwd 1m"
  - "turn left"
  - "fwd 2m"
  - "pic"
  - "del 3"
  - "done"
replies:
  - {turn: 5, match: 'Deleted step 3'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
