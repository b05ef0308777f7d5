name: shuffle queried then used after a photo
tags: [act_instruction, act_save, act_query_task, act_use_task, act_finish]
world: office
turns:
  - "face east"
  - "move forward 2 m"
  - "turn around"
  - "name this task shuffle"
  - "what does shuffle do?"
  - "take a photo"
  - "then do shuffle"
  - "and we're done"
replies:
  - {turn: 4, match: 'Saved ''shuffle'''}
  - {turn: 5, match: '(?is)''shuffle'' is:.*1\. face east'}
  - {turn: 6, match: 'Added step 1'}
  - {turn: 7, match: 'Using your task ''shuffle'''}
  - {turn: 8, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Photo() then 2),
  V(2, do Face(0) then 3)
  ::V(3, do Move(2, 0, 0, 0.5, 0.5) then 4)
  ::V(4, do Move(0, 0, 3.1416, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
tasks: [shuffle]
