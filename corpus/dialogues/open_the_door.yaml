name: open the door
tags: [hole_verb, photo]
world: office
turns:
  - "open the door"
  - "take a picture of the door"
  - "done"
replies:
  - {turn: 1, match: 'I can''t'}
program: |
  P(V(1, do Photo() then 2),
  V(2, end)
  ::nil)
