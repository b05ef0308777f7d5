name: polite kitchen photo then office
tags: [act_instruction, navigate, photo]
world: office
turns:
  - "could you please go to the kitchen and take a photo"
  - "then head over to the office"
  - "that's everything, thank you"
replies:
  - {turn: 1, match: 'Added steps 1-2: go to the kitchen; take a photo'}
  - {turn: 2, match: 'Added step 3: go to the office'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("office") then 4)
  ::V(4, end)
  ::nil)
