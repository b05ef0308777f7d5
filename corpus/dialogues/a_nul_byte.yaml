name: a nul byte
tags: [bad_input, turn]
world: office
turns:
  - "\x00"
  - "turn left"
  - "done"
replies:
  - {turn: 1, match: 'I''m listening\.'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
