name: ten feet then stop
tags: [do, move, end, feet_degrees]
world: office
turns:
  - "go forward ten feet"
  - "then stop"
replies:
  - {turn: 1, match: 'So far: Move 3\.05 m\.'}
  - {turn: 2, match: 'Done: that is the whole task\.'}
program: |
  P(V(1, do Move(3.048, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
