# tests/test_chat.py: reading back and showing the program.
name: plan with a branch
tags: [read_back, show_program, if, visible, photo, turn]
world: office
turns:
  - "if you see the crate take a picture otherwise turn left"
  - "that's all"
  - "what's the plan"
  - "show me the program"
replies:
  - {turn: 3, match: '1\.'}
  - {turn: 4, match: '^P\(V\(1, if Visible\("crate"\) then 2 else 3\)'}
program: |
  P(V(1, if Visible("crate") then 2 else 3),
  V(2, do Photo() then 4)
  ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
