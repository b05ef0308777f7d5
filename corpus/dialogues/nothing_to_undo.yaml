name: nothing to undo
tags: [undo]
world: office
turns:
  - "undo"
  - "say hi"
  - "done"
replies:
  - {turn: 1, match: 'There is nothing to undo\.'}
program: |
  P(V(1, do Say("hi") then 2),
  V(2, end)
  ::nil)
