name: meeting news is not a move
tags: [act_instruction, act_not_instruction, act_finish]
world: office
turns:
  - "go to the office"
  - "the meeting got moved to 3pm"
  - "say meeting at 3"
  - "that's the task"
replies:
  - {turn: 2, match: '(?s)^(?!.*(Added|Changed|Deleted|Replaced|Inserted|Moved) step)'}
  - {turn: 3, match: 'Added step 2'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Say("meeting at 3") then 3)
  ::V(3, end)
  ::nil)
