name: pick up the box
tags: [hole_verb, navigate]
world: office
turns:
  - "pick up the box"
  - "go to the box"
  - "done"
replies:
  - {turn: 1, match: 'I can''t'}
program: |
  P(V(1, do Navigate("crate") then 2),
  V(2, end)
  ::nil)
