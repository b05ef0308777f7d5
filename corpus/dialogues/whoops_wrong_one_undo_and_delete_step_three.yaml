name: whoops wrong one undo and delete step three
tags: [act_undo, act_delete, self_correction]
world: office
turns:
  - "go to the lab"
  - "wait 3 seconds"
  - "take a photo"
  - "turn right"
  - "delete step 2"
  - "whoops wrong one, undo"
  - "delete step 3"
  - "done"
replies:
  - {turn: 5, match: 'Deleted step 2 \(wait 3 s\)'}
  - {turn: 6, match: 'Undone: deleted step 2 \(wait 3 s\) is back'}
  - {turn: 7, match: 'Deleted step 3 \(take a photo\)'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Wait(3) then 3)
  ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
