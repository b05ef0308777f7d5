name: sorry make it five seconds
tags: [make_it, correction, wait]
world: office
turns:
  - "wait two seconds"
  - "sorry, make it five seconds"
  - "done"
replies:
  - {turn: 2, match: 'Changed step 1: wait 2 s → wait 5 s\.'}
program: |
  P(V(1, do Wait(5) then 2),
  V(2, end)
  ::nil)
