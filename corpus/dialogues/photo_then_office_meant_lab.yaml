name: photo then office meant lab
tags: [act_correct, photo, navigate]
world: office
turns:
  - "take a photo and then go to the office"
  - "I meant the lab"
  - "that's everything"
replies:
  - {turn: 2, match: 'Changed step 2: go to the office → go to the lab'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Photo() then 2),
  V(2, do Navigate("lab") then 3)
  ::V(3, end)
  ::nil)
