name: how long a minute
tags: [hole_wait, wait, navigate]
world: office
turns:
  - "go to the kitchen"
  - "and wait"
  - "a minute"
  - "done"
replies:
  - {turn: 2, match: 'How long should I wait\?'}
  - {turn: 3, match: 'Step 2 is now: wait 60 s\.'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Wait(60) then 3)
  ::V(3, end)
  ::nil)
