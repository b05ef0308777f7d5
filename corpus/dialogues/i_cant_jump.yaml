name: i cant jump
tags: [hole_verb, say]
world: office
turns:
  - "jump"
  - "say hi"
  - "done"
replies:
  - {turn: 1, match: 'I can''t jump\.'}
program: |
  P(V(1, do Say("hi") then 2),
  V(2, end)
  ::nil)
