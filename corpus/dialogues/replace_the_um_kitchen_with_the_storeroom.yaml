name: replace the um kitchen with the storeroom
tags: [act_replace, navigate, fillers]
world: office
turns:
  - "go to the kitchen"
  - "take a picture"
  - "go to the lab"
  - "uh, replace the, um, the kitchen with the storeroom"
  - "yeah that's it"
replies:
  - {turn: 4, match: '(Replaced|Changed) step 1: go to the kitchen → go to the storeroom'}
program: |
  P(V(1, do Navigate("storeroom") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("lab") then 4)
  ::V(4, end)
  ::nil)
