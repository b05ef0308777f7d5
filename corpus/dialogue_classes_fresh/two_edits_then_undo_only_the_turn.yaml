# Two edits in a row: the undo takes back only the second one (the turn's direction);
# the move keeps its new distance.
name: two edits then undo only the turn
tags: [edits_change_not_add, undo, distance, direction, move, turn]
world: office
turns:
  - "go forward 1 metre"
  - "turn left"
  - "make the move 3 metres"
  - "and make the turn a right"
  - "hmm, undo that"
  - "done"
replies:
  - {turn: 3, match: 'Changed step 1: move forward 1 m → move forward 3 m'}
  - {turn: 3, match: '^(?![\s\S]*Added)'}
  - {turn: 4, match: '(Changed|Replaced) step 2: turn 90° left → turn 90° right'}
  - {turn: 4, match: '^(?![\s\S]*Added)'}
  - {turn: 5, match: 'Undone: changed step 2'}
  - {turn: 5, match: '^(?![\s\S]*move forward 1 m)'}
program: |
  P(V(1, do Move(3, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
