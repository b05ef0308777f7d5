name: how long five seconds
tags: [hole_wait, wait, photo]
world: office
turns:
  - "wait"
  - "five seconds"
  - "then take a picture"
  - "done"
replies:
  - {turn: 1, match: 'How long should I wait\?'}
  - {turn: 2, match: 'Step 1 is now: wait 5 s\.'}
program: |
  P(V(1, do Wait(5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
