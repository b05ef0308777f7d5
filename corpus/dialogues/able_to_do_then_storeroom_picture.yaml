name: able to do then storeroom picture
tags: [act_help, act_instruction, navigate, photo]
world: office
turns:
  - "hi, what are you able to do?"
  - "could you go to the storeroom and take a picture"
  - "thanks, that's it"
replies:
  - {turn: 1, match: 'I can move'}
  - {turn: 2, match: 'Added steps 1-2: go to the storeroom; take a photo'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("storeroom") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
