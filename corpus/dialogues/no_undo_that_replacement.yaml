name: no undo that replacement
tags: [act_undo, act_replace, wait]
world: office
turns:
  - "go to the storeroom"
  - "wait 5 seconds"
  - "take a picture"
  - "replace step 2 with turn right"
  - "no, undo that"
  - "done"
replies:
  - {turn: 4, match: 'Replaced step 2: wait 5 s → turn 90° right'}
  - {turn: 5, match: 'Undone: changed step 2 is back to: wait 5 s'}
program: |
  P(V(1, do Navigate("storeroom") then 2),
  V(2, do Wait(5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
