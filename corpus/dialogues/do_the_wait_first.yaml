name: do the wait first
tags: [act_move, wait, terse]
world: office
turns:
  - "go to the blue cone"
  - "take a photo"
  - "wait 3 seconds"
  - "do the wait first"
  - "that is all"
replies:
  - {turn: 4, match: 'Moved step 3 \(wait 3 s\) before step 1'}
program: |
  P(V(1, do Wait(3) then 2),
  V(2, do Navigate("blue cone") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
