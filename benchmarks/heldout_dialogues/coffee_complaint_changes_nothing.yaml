name: coffee complaint changes nothing
tags: [act_instruction, act_not_instruction, act_finish]
world: office
turns:
  - "go to the kitchen"
  - "ugh the coffee here is awful"
  - "take a photo"
  - "ok done"
replies:
  - {turn: 2, match: '(?s)^(?!.*(Added|Changed|Deleted|Replaced|Inserted|Moved) step)'}
  - {turn: 3, match: 'Added step 2'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
