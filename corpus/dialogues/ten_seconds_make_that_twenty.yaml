name: ten seconds make that twenty
tags: [do, wait, selfcorrection]
world: office
turns:
  - "wait ten seconds, make that twenty"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: wait 20 s\.'}
program: |
  P(V(1, do Wait(20) then 2),
  V(2, end)
  ::nil)
