# The landmark edit changes the if's condition; both branches stay as they were and nothing is added.
name: red cone check sorry i meant the blue one
tags: [edits_change_not_add, landmark, if, visible, photo, turn]
world: office
turns:
  - "if you can see the red cone take a photo, otherwise turn around"
  - "sorry, I meant the blue cone, not the red one"
  - "done"
replies:
  - {turn: 2, match: '(Changed|Replaced) step 1'}
  - {turn: 2, match: 'blue cone'}
  - {turn: 2, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, if Visible("blue cone") then 2 else 3),
  V(2, do Photo() then 4)
  ::V(3, do Move(0, 0, 3.1416, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
