name: thanks between office steps
tags: [act_instruction, act_smalltalk, act_finish]
world: office
turns:
  - "go to the office"
  - "thanks!"
  - "now take a photo"
  - "done"
replies:
  - {turn: 2, match: '(?s)^(?!.*(Added|Changed|Deleted|Replaced|Inserted|Moved) step)'}
  - {turn: 3, match: 'Added step 2'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
