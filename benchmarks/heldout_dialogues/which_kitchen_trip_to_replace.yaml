name: which kitchen trip to replace
tags: [act_instruction, act_ask, act_replace, act_finish]
world: office
turns:
  - "go to the kitchen"
  - "take a photo"
  - "go to the kitchen"
  - "instead of going to the kitchen, go to the storeroom"
  - "the last one"
  - "done"
replies:
  - {turn: 4, match: 'Do you mean step 1 \(go to the kitchen\) or step 3 \(go to the kitchen\)'}
  - {turn: 5, match: 'Replaced step 3'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("storeroom") then 4)
  ::V(4, end)
  ::nil)
