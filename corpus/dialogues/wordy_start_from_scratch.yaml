name: wordy start from scratch
tags: [act_restart]
world: office
turns:
  - "so what I'd like you to do first is go over to the coffee machine"
  - "and after that I'd like you to say coffee time"
  - "actually you know what, let's throw all of that away and start from scratch"
  - "what I really want is for you to go to the charging dock"
  - "and then just wait there for 10 seconds"
  - "great, I think that's everything"
replies:
  - {turn: 3, match: 'Started (over|a new task)'}
  - {turn: 4, match: 'Added step 1: go to the charging dock\.'}
  - {turn: 5, match: 'Added step 2: wait 10 s\.'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("charging dock") then 2),
  V(2, do Wait(10) then 3)
  ::V(3, end)
  ::nil)
tasks: []
