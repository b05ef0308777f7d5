name: undo the delete says it is back
tags: [numbering_and_replies, act_delete, act_undo]
world: office
turns:
  - "go to the office"
  - "take a photo"
  - "wait 2 seconds"
  - "scratch the photo"
  - "undo the delete"
  - "that's all"
replies:
  - {turn: 4, match: 'Deleted step 2 \(take a photo\)'}
  - {turn: 5, match: 'Undone: deleted step 2 \(take a photo\)'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Wait(2) then 4)
  ::V(4, end)
  ::nil)
