name: espresso order corrected
tags: [act_instruction, act_correct, act_finish]
world: office
turns:
  - "go to the barista"
  - "say one espresso"
  - "oops, I meant say two espressos"
  - "then come back to the office"
  - "that's all"
replies:
  - {turn: 3, match: 'Changed step 2'}
  - {turn: 4, match: 'Added step 3'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("barista") then 2),
  V(2, do Say("two espressos") then 3)
  ::V(3, do Navigate("office") then 4)
  ::V(4, end)
  ::nil)
