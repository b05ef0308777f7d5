name: two deletes then undo the latest
tags: [numbering_and_replies, act_delete, act_undo]
world: office
turns:
  - "go to the lab"
  - "turn left"
  - "take a photo"
  - "say bye"
  - "delete step 4"
  - "delete step 2"
  - "undo"
  - "done"
replies:
  - {turn: 6, match: 'Deleted step 2 \(turn 90° left\)'}
  - {turn: 7, match: 'Undone: deleted step 2 \(turn 90° left\)'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
