name: wait inserted before the photo
tags: [act_instruction, act_insert, act_finish]
world: office
turns:
  - "go to the lab"
  - "take a photo"
  - "before step 2, wait 3 seconds"
  - "done"
replies:
  - {turn: 3, match: 'Inserted before step 2'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Wait(3) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
