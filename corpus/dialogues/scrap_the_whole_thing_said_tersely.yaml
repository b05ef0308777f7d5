name: scrap the whole thing said tersely
tags: [act_restart]
world: office
turns:
  - "forward 2 m"
  - "turn left"
  - "take photo"
  - "scrap the whole thing"
  - "face south"
  - "wait 2 s"
  - "done"
replies:
  - {turn: 4, match: 'Started (over|a new task)'}
  - {turn: 5, match: 'Added step 1: face south\.'}
  - {turn: 6, match: 'Added step 2: wait 2 s\.'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Face(-1.5708) then 2),
  V(2, do Wait(2) then 3)
  ::V(3, end)
  ::nil)
tasks: []
