name: water bottle inline otherwise
tags: [act_instruction, act_finish]
world: office
turns:
  - "if u see the water bottle say found it otherwise say no bottle"
  - "then go to the office"
  - "that's everything"
replies:
  - {turn: 2, match: 'Added step 4'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, if Visible("water bottle") then 2 else 3),
  V(2, do Say("found it") then 4)
  ::V(3, do Say("no bottle") then 4)
  ::V(4, do Navigate("office") then 5)
  ::V(5, end)
  ::nil)
