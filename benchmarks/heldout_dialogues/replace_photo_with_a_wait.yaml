name: replace photo with a wait
tags: [act_instruction, act_replace, act_finish]
world: office
turns:
  - "go to the kitchen"
  - "take a photo"
  - "go to the lab"
  - "replace step 2 with wait 5 seconds"
  - "ok done"
replies:
  - {turn: 4, match: 'Replaced step 2'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Wait(5) then 3)
  ::V(3, do Navigate("lab") then 4)
  ::V(4, end)
  ::nil)
