name: what does the code look like
tags: [act_show]
world: office
turns:
  - "um, go to the storeroom"
  - "wait 4 seconds"
  - "so what does the code look like?"
  - "ok, we're done"
replies:
  - {turn: 3, match: 'P\(V\(1, '}
  - {turn: 3, match: 'Wait\(4\)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("storeroom") then 2),
  V(2, do Wait(4) then 3)
  ::V(3, end)
  ::nil)
tasks: []
