name: north probably
tags: [session, hedge, hole_face, face]
world: office
turns:
  - "face"
  - "north, probably"
  - "done"
replies:
  - {turn: 1, match: 'Which way should I face: north, south, east or west\?'}
  - {turn: 2, match: '^(?![\s\S]*Which way should I face)'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Face(1.5708) then 2),
  V(2, end)
  ::nil)
