name: make the move four feet
tags: [edits_change_not_add, distance, move, feet]
world: office
turns:
  - "move forward 2 metres"
  - "turn left"
  - "make the move four feet"
  - "done"
replies:
  - {turn: 3, match: 'Changed step 1: move forward 2 m → move forward 1\.22 m'}
  - {turn: 3, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, do Move(1.2192, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
