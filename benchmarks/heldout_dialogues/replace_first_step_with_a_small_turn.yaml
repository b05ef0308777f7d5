name: replace first step with a small turn
tags: [act_instruction, act_replace, act_finish]
world: office
turns:
  - "move forward 1 meter"
  - "say checking"
  - "could you replace step 1 with turn right 45 degrees"
  - "thanks, that's it"
replies:
  - {turn: 3, match: 'Replaced step 1'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, -0.7854, 0.5, 0.5) then 2),
  V(2, do Say("checking") then 3)
  ::V(3, end)
  ::nil)
