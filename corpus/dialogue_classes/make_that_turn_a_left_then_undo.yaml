name: make that turn a left then undo
tags: [edits_change_not_add, undo, direction, turn]
world: office
turns:
  - "go to the office"
  - "turn right"
  - "take a photo"
  - "actually make that turn a left"
  - "undo that"
  - "done"
replies:
  - {turn: 4, match: '(Changed|Replaced) step 2: turn 90° right → turn 90° left'}
  - {turn: 5, match: 'Undone: changed step 2'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
