name: undo that is all
tags: [undo, end, say]
world: office
turns:
  - "say hi"
  - "that's all"
  - "undo"
  - "say bye"
  - "done"
replies:
  - {turn: 3, match: 'Undone\. So far: Say "hi"\. What should I do next\?'}
program: |
  P(V(1, do Say("hi") then 2),
  V(2, do Say("bye") then 3)
  ::V(3, end)
  ::nil)
