name: drop the wait the five second one
tags: [act_ask, act_delete, wait]
world: office
turns:
  - "wait 2 seconds"
  - "go to the lab"
  - "wait 5 seconds"
  - "take a photo"
  - "drop the wait"
  - "the 5 second one"
  - "done"
replies:
  - {turn: 5, match: 'Do you mean step 1 \(wait 2 s\) or step 3 \(wait 5 s\)\?'}
  - {turn: 6, match: 'Deleted step 3 \(wait 5 s\)'}
program: |
  P(V(1, do Wait(2) then 2),
  V(2, do Navigate("lab") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
