name: what does turn around do
tags: [act_query_task, act_save, act_use_task]
world: office
turns:
  - "turn left 90 degrees"
  - "turn left 90 degrees"
  - "say I turned around"
  - "save this as turn around"
  - "what does turn around do?"
  - "go to the office"
  - "turn around"
  - "done"
replies:
  - {turn: 5, match: '''turn around'' is:'}
  - {turn: 5, match: '1\. Turn 90° left\.'}
  - {turn: 5, match: '3\. Say "I turned around"\.'}
  - {turn: 7, match: 'Using your task ''turn around'''}
  - {turn: 7, match: 'Added steps 2-4'}
  - {turn: 8, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
  ::V(4, do Say("I turned around") then 5)
  ::V(5, end)
  ::nil)
tasks: [turn around]
