name: undo a stray turn
tags: [act_instruction, act_undo, act_finish]
world: office
turns:
  - "go to the lab"
  - "take a photo"
  - "turn left"
  - "undo"
  - "face north"
  - "thats it"
replies:
  - {turn: 4, match: 'Undone'}
  - {turn: 5, match: 'Added step 3'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Face(1.5708) then 4)
  ::V(4, end)
  ::nil)
