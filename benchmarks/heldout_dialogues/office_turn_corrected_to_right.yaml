name: office turn corrected to right
tags: [act_instruction, act_correct, act_finish]
world: office
turns:
  - "go to the office"
  - "turn left"
  - "wait no, i meant right"
  - "say hello there"
  - "done"
replies:
  - {turn: 3, match: 'Changed step 2'}
  - {turn: 4, match: 'Added step 3'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, do Say("hello there") then 4)
  ::V(4, end)
  ::nil)
