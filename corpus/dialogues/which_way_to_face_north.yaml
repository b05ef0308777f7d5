name: which way to face north
tags: [hole_face, hole_direction, face, photo]
world: office
turns:
  - "face"
  - "north"
  - "take a picture"
  - "done"
replies:
  - {turn: 1, match: 'Which way should I face: north, south, east or west\?'}
  - {turn: 2, match: 'Step 1 is now: face north\.'}
program: |
  P(V(1, do Face(1.5708) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
