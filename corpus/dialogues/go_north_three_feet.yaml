name: go north three feet
tags: [do, face, move, feet_degrees]
world: office
turns:
  - "go north three feet"
  - "done"
replies:
  - {turn: 1, match: 'Added steps 1\-2: face north; move forward 0\.91 m\.'}
program: |
  P(V(1, do Face(1.5708) then 2),
  V(2, do Move(0.9144, 0, 0, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
