name: remove the photo then oops undo
tags: [numbering_and_replies, act_delete, act_undo, face, move]
world: office
turns:
  - "face west"
  - "go forward 4 metres"
  - "take a photo"
  - "remove the photo"
  - "oops, undo that"
  - "done"
replies:
  - {turn: 4, match: 'Deleted step 3 \(take a photo\)'}
  - {turn: 5, match: 'Undone: deleted step 3 \(take a photo\) is back'}
program: |
  P(V(1, do Face(3.1416) then 2),
  V(2, do Move(4, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
