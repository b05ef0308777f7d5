# The undo takes back only the latest change (the direction), not the turn itself.
name: actually no undo that only the change
tags: [edits_change_not_add, undo, turn]
world: office
turns:
  - "go to the lab"
  - "turn left"
  - "make it a right turn"
  - "actually no, undo that"
  - "done"
replies:
  - {turn: 3, match: '(Changed|Replaced) step 2: turn 90° left → turn 90° right'}
  - {turn: 4, match: 'Undone: changed step 2'}
  - {turn: 4, match: '^(?![\s\S]*added step)'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
