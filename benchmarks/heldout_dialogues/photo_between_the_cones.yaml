name: photo between the cones
tags: [act_instruction, act_insert, act_finish]
world: office
turns:
  - "go to the red cone"
  - "go to the blue cone"
  - "go to the crate"
  - "between 2 and 3 add a photo"
  - "finished!"
replies:
  - {turn: 4, match: 'Inserted (after step 2|before step 3)'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("red cone") then 2),
  V(2, do Navigate("blue cone") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Navigate("crate") then 5)
  ::V(5, end)
  ::nil)
