name: office door open question
tags: [act_instruction, navigate, if, say]
world: office
turns:
  - "go to the office door"
  - "if the door is open, go to the office, otherwise say the door is shut"
  - "and that's the lot"
replies:
  - {turn: 1, match: 'Added step 1: go to the office door'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office door") then 2),
  V(2, if Asked("is the door open?") then 3 else 4)
  ::V(3, do Navigate("office") then 5)
  ::V(4, do Say("the door is shut") then 5)
  ::V(5, end)
  ::nil)
