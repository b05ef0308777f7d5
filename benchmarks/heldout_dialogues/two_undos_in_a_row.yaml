name: two undos in a row
tags: [act_instruction, act_undo, act_finish]
world: office
turns:
  - "go to the hallway"
  - "turn right"
  - "take a photo"
  - "undo"
  - "undo again"
  - "then go to the lab"
  - "done"
replies:
  - {turn: 4, match: 'Undone'}
  - {turn: 5, match: 'Undone'}
  - {turn: 6, match: 'Added step 2'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Navigate("lab") then 3)
  ::V(3, end)
  ::nil)
