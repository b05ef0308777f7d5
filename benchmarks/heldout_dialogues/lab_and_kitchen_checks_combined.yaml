name: lab and kitchen checks combined
tags: [act_instruction, act_save, act_query_task, act_use_task, act_finish]
world: office
turns:
  - "go to the lab"
  - "say lab ok"
  - "save it as lab check"
  - "go to the kitchen"
  - "say kitchen ok"
  - "save as kitchen check"
  - "remind me what lab check is"
  - "do lab check"
  - "then do kitchen check"
  - "that's the whole task"
replies:
  - {turn: 3, match: 'Saved ''lab check'''}
  - {turn: 6, match: 'Saved ''kitchen check'''}
  - {turn: 7, match: '(?is)''lab check'' is:.*go to the lab'}
  - {turn: 8, match: 'Using your task ''lab check'''}
  - {turn: 9, match: 'Using your task ''kitchen check'''}
  - {turn: 10, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Say("lab ok") then 3)
  ::V(3, do Navigate("kitchen") then 4)
  ::V(4, do Say("kitchen ok") then 5)
  ::V(5, end)
  ::nil)
tasks: [lab check, kitchen check]
