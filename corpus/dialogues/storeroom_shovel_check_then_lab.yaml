name: storeroom shovel check then lab
tags: [act_instruction, navigate, if, photo, say]
world: office
turns:
  - "head to the storeroom"
  - "if you spot the shovel, take a photo, otherwise say no shovel here"
  - "then go to the lab"
  - "all done"
replies:
  - {turn: 1, match: 'Added step 1: go to the storeroom'}
  - {turn: 3, match: 'Added step 5: go to the lab'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("storeroom") then 2),
  V(2, if Visible("shovel") then 3 else 4)
  ::V(3, do Photo() then 5)
  ::V(4, do Say("no shovel here") then 5)
  ::V(5, do Navigate("lab") then 6)
  ::V(6, end)
  ::nil)
