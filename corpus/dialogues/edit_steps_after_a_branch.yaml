# tests/test_chat.py: step numbers follow the read-back even with branches.
name: edit steps after a branch
tags: [delete_step, change_step, if, visible, read_back]
world: office
turns:
  - "if you see the crate take a picture otherwise turn left"
  - "then say hi"
  - "what's the plan"
  - "delete step 3"
  - "change step 4 to turn right"
  - "that's all"
replies:
  - {turn: 3, match: '^1\. if see crate: go to step 2, otherwise step 5\n2\. Photo, then step 3\n3\. Say "hi", then step 4\n4\. end\n5\. Turn 90° left, then step 3$'}
program: |
  P(V(1, if Visible("crate") then 2 else 4),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::V(4, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::nil)
