# tests/test_chat.py: step numbers follow the read-back even with branches.
name: edit steps after a branch
tags: [delete_step, change_step, if, visible, read_back]
world: office
turns:
  - "if you see the crate take a picture otherwise turn left"
  - "then say hi"
  - "what's the plan"
  - "delete step 4"
  - "change step 3 to turn right"
  - "that's all"
replies:
  - {turn: 3, match: '^1\. If I see the crate:\n   2\. Take a photo\.\n   Otherwise:\n   3\. Turn 90° left\.\n4\. Say "hi"\.$'}
  - {turn: 4, match: '^Deleted step 4 \(say "hi"\)\.'}
  - {turn: 5, match: '^Changed step 3: turn 90° left → turn 90° right\.'}
program: |
  P(V(1, if Visible("crate") then 2 else 3),
  V(2, do Photo() then 4)
  ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
