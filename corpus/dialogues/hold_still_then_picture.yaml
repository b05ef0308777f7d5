name: hold still then picture
tags: [do, wait, photo]
world: office
turns:
  - "hold still for 20 seconds"
  - "then take a picture"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: wait 20 s\.'}
program: |
  P(V(1, do Wait(20) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
