name: remove the last step then storeroom
tags: [act_instruction, act_delete, act_finish]
world: office
turns:
  - "go to the shovel"
  - "take a photo"
  - "turn around"
  - "remove the last step"
  - "head to the storeroom"
  - "ok done"
replies:
  - {turn: 4, match: 'Deleted step 3'}
  - {turn: 5, match: 'Added step 3'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("shovel") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("storeroom") then 4)
  ::V(4, end)
  ::nil)
