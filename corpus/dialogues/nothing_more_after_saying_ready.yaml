name: nothing more after saying ready
tags: [act_finish]
world: office
turns:
  - "go to the lab"
  - "wait 2 seconds"
  - "say ready when you are"
  - "nothing more"
replies:
  - {turn: 3, match: 'Added step 3: say "ready when you are"\.'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Wait(2) then 3)
  ::V(3, do Say("ready when you are") then 4)
  ::V(4, end)
  ::nil)
tasks: []
