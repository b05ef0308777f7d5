name: which turn gets 45 degrees
tags: [act_instruction, act_ask, act_correct, act_finish]
world: office
turns:
  - "turn left"
  - "move forward 2 meters"
  - "turn right"
  - "make the turn 45 degrees"
  - "step 3"
  - "that's it"
replies:
  - {turn: 4, match: 'Do you mean step 1 .*step 3'}
  - {turn: 5, match: '(Changed|Replaced) step 3'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Move(2, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Move(0, 0, -0.7854, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
