name: which way to face west
tags: [hole_face, hole_direction, face]
world: office
turns:
  - "face"
  - "uh west"
  - "done"
replies:
  - {turn: 1, match: 'Which way should I face: north, south, east or west\?'}
  - {turn: 2, match: 'Step 1 is now: face west\.'}
program: |
  P(V(1, do Face(3.1416) then 2),
  V(2, end)
  ::nil)
