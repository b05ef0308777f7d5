name: scratch that face east
tags: [selfcorrection, face]
world: office
turns:
  - "face north, uh, scratch that, face east"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: face east\.'}
program: |
  P(V(1, do Face(0) then 2),
  V(2, end)
  ::nil)
