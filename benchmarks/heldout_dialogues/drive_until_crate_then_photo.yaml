name: drive until crate then photo
tags: [act_instruction, act_not_instruction, act_finish]
world: office
turns:
  - "drive forward until you see the crate"
  - "btw the crate is super heavy lol"
  - "then snap a pic"
  - "turn around"
  - "done, thx"
replies:
  - {turn: 1, match: 'move forward until I see the crate'}
  - {turn: 2, match: '(?s)^(?!.*(Added|Changed|Deleted|Replaced|Inserted|Moved) step)'}
  - {turn: 3, match: 'Added step 2'}
  - {turn: 4, match: 'Added step 3'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("crate") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Move(0, 0, 3.1416, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
