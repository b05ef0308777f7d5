name: make the otherwise turn a right one
tags: [edits_change_not_add, direction, if, turn]
world: office
turns:
  - "if you see the barista say hello, otherwise turn left"
  - "make the turn a right one"
  - "done"
replies:
  - {turn: 2, match: '(Changed|Replaced) step 3: turn 90° left → turn 90° right'}
  - {turn: 2, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, if Visible("barista") then 2 else 3),
  V(2, do Say("hello") then 4)
  ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
