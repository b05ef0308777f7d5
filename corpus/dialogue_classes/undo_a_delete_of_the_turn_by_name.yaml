name: undo a delete of the turn by name
tags: [numbering_and_replies, act_delete, act_undo]
world: office
turns:
  - "say hi"
  - "turn left"
  - "say bye"
  - "delete the turn"
  - "undo"
  - "that's it"
replies:
  - {turn: 4, match: 'Deleted step 2 \(turn 90° left\)'}
  - {turn: 5, match: 'Undone: deleted step 2 \(turn 90° left\)'}
program: |
  P(V(1, do Say("hi") then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Say("bye") then 4)
  ::V(4, end)
  ::nil)
