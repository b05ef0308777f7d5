name: can i see the igl for a turn
tags: [act_show]
world: office
turns:
  - "turn left"
  - "move forward 2 meters"
  - "can I see the IGL for that?"
  - "that's it"
replies:
  - {turn: 3, match: 'P\(V\(1, do Move\(0, 0, 1\.5708, 0\.5, 0\.5\) then 2\)'}
  - {turn: 3, match: 'Move\(2, 0, 0, 0\.5, 0\.5\)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Move(2, 0, 0, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
tasks: []
