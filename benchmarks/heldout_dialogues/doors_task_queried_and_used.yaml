name: doors task queried and used
tags: [act_instruction, act_save, act_query_task, act_use_task, act_finish]
world: office
turns:
  - "go to the door"
  - "wait 3 seconds"
  - "go to the office door"
  - "save that as doors"
  - "um what was in doors"
  - "ok, use doors"
  - "then take a photo"
  - "that's all"
replies:
  - {turn: 4, match: 'Saved ''doors'''}
  - {turn: 5, match: '(?is)''doors'' is:.*1\. go to the door'}
  - {turn: 6, match: 'Using your task ''doors'''}
  - {turn: 7, match: 'Added step 4'}
  - {turn: 8, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("door") then 2),
  V(2, do Wait(3) then 3)
  ::V(3, do Navigate("office door") then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
tasks: [doors]
