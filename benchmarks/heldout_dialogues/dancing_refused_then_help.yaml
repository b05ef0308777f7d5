name: dancing refused then help
tags: [act_instruction, act_help, act_not_instruction, act_finish]
world: office
turns:
  - "dance for me"
  - "what can you do then"
  - "fine, turn around"
  - "and take a picture"
  - "ok finished"
replies:
  - {turn: 1, match: 'I can''t dance'}
  - {turn: 2, match: 'I can move, turn'}
  - {turn: 3, match: 'Added step 1'}
  - {turn: 4, match: 'Added step 2'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
