name: ask about a task with an if
tags: [act_query_task, act_save, act_use_task]
world: office
turns:
  - "if you see the crate, say crate, otherwise turn left"
  - "save this as crate check"
  - "what is crate check?"
  - "go to the storeroom"
  - "crate check"
  - "that's all"
replies:
  - {turn: 3, match: '''crate check'' is:'}
  - {turn: 3, match: '1\. If I see the crate:'}
  - {turn: 3, match: '2\. Say "crate"\.'}
  - {turn: 3, match: 'Otherwise:'}
  - {turn: 3, match: '3\. Turn 90° left\.'}
  - {turn: 5, match: 'Using your task ''crate check'''}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("storeroom") then 2),
  V(2, if Visible("crate") then 3 else 4)
  ::V(3, do Say("crate") then 5)
  ::V(4, do Move(0, 0, 1.5708, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
tasks: [crate check]
