name: perhaps ten seconds
tags: [session, hedge, hole_wait, wait, british]
world: office
turns:
  - "go to the kitchen"
  - "wait"
  - "perhaps ten seconds?"
  - "done"
replies:
  - {turn: 3, match: '^(?![\s\S]*How long should I wait)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Wait(10) then 3)
  ::V(3, end)
  ::nil)
