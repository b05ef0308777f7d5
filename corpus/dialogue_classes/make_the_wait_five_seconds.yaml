name: make the wait five seconds
tags: [edits_change_not_add, value, wait, photo]
world: office
turns:
  - "wait 10 seconds"
  - "take a picture"
  - "make the wait five seconds"
  - "done"
replies:
  - {turn: 3, match: 'Changed step 1: wait 10 s → wait 5 s'}
program: |
  P(V(1, do Wait(5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
