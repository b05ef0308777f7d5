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
  - {turn: 3, match: 'Undone: done: that is the whole task \(1 step\)\.'}
program: |
  P(V(1, do Say("hi") then 2),
  V(2, do Say("bye") then 3)
  ::V(3, end)
  ::nil)
