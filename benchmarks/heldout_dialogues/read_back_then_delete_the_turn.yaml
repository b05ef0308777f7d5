name: read back then delete the turn
tags: [act_instruction, act_readback, act_delete, act_finish]
world: office
turns:
  - "fwd 3 ft"
  - "turn right 30 degrees"
  - "pic"
  - "read it back pls"
  - "delete 2"
  - "ok done"
replies:
  - {turn: 4, match: '(?is)1\. move forward 0\.91 m.*2\. turn 30° right'}
  - {turn: 5, match: 'Deleted step 2'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0.9144, 0, 0, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
