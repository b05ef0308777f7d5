name: add a wait after the goodbye
tags: [edits_change_not_add, insert, wait, say]
world: office
turns:
  - "say hello"
  - "wait 2 seconds"
  - "say goodbye"
  - "add a wait of 4 seconds after the goodbye"
  - "done"
replies:
  - {turn: 4, match: 'Inserted after step 3: wait 4 s'}
program: |
  P(V(1, do Say("hello") then 2),
  V(2, do Wait(2) then 3)
  ::V(3, do Say("goodbye") then 4)
  ::V(4, do Wait(4) then 5)
  ::V(5, end)
  ::nil)
