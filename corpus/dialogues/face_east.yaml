name: face east
tags: [do, face]
world: office
turns:
  - "face east"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: face east\.'}
program: |
  P(V(1, do Face(0) then 2),
  V(2, end)
  ::nil)
