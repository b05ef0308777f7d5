# "face south, not north" changes the face step; it is not a second face step.
name: actually face south not north
tags: [edits_change_not_add, direction, face, move, british]
world: office
turns:
  - "face north"
  - "go forward 2 metres"
  - "actually face south, not north"
  - "done"
replies:
  - {turn: 3, match: '(Changed|Replaced) step 1: face north → face south'}
  - {turn: 3, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, do Face(-1.5708) then 2),
  V(2, do Move(2, 0, 0, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
