name: how does greeting go
tags: [act_query_task, act_save, act_use_task]
world: office
turns:
  - "go to the door"
  - "say welcome to the office"
  - "wait 2 seconds"
  - "name this task greeting"
  - "how does greeting go?"
  - "go to the lab"
  - "then greeting"
  - "that's everything"
replies:
  - {turn: 5, match: '''greeting'' is:'}
  - {turn: 5, match: '2\. Say "welcome to the office"\.'}
  - {turn: 5, match: '3\. Wait 2 s\.'}
  - {turn: 7, match: 'Using your task ''greeting'''}
  - {turn: 8, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Navigate("door") then 3)
  ::V(3, do Say("welcome to the office") then 4)
  ::V(4, do Wait(2) then 5)
  ::V(5, end)
  ::nil)
tasks: [greeting]
