name: delete step two then undo brings it back
tags: [numbering_and_replies, act_delete, act_undo]
world: office
turns:
  - "go to the lab"
  - "wait 3 seconds"
  - "take a photo"
  - "delete step 2"
  - "undo"
  - "done"
replies:
  - {turn: 4, match: 'Deleted step 2 \(wait 3 s\)'}
  - {turn: 5, match: 'Undone: deleted step 2 \(wait 3 s\)'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Wait(3) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
