name: show program tersely
tags: [act_show]
world: office
turns:
  - "forward 1 m"
  - "turn right 90 degrees"
  - "forward 1 m"
  - "show program"
  - "done"
replies:
  - {turn: 4, match: 'P\(V\(1, do Move\(1, 0, 0, 0\.5, 0\.5\) then 2\)'}
  - {turn: 4, match: 'Move\(0, 0, -1\.5708, 0\.5, 0\.5\)'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
tasks: []
