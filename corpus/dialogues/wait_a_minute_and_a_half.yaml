name: wait a minute and a half
tags: [do, wait, numbers]
world: office
turns:
  - "wait a minute and a half"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: wait 90 s\.'}
program: |
  P(V(1, do Wait(90) then 2),
  V(2, end)
  ::nil)
