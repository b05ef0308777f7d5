name: undo before anything
tags: [act_instruction, act_undo, act_finish]
world: office
turns:
  - "undo"
  - "ok, go to the storeroom"
  - "take a photo"
  - "that's the task"
replies:
  - {turn: 1, match: 'nothing to undo'}
  - {turn: 2, match: 'Added step 1'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("storeroom") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
