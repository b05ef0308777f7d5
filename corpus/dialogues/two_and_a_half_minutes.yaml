name: two and a half minutes
tags: [numbers, wait]
world: office
turns:
  - "wait two and a half minutes"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: wait 150 s\.'}
program: |
  P(V(1, do Wait(150) then 2),
  V(2, end)
  ::nil)
