name: make the move two metres not three
tags: [edits_change_not_add, distance, move, british]
world: office
turns:
  - "move forward three metres"
  - "say hi"
  - "make the move two metres not three"
  - "done"
replies:
  - {turn: 3, match: 'Changed step 1: move forward 3 m → move forward 2 m'}
  - {turn: 3, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, do Say("hi") then 3)
  ::V(3, end)
  ::nil)
