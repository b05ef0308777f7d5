name: let us see the code so far
tags: [act_show]
world: office
turns:
  - "face west"
  - "move right 2 meters"
  - "let's see the code so far"
  - "say in position"
  - "that's it"
replies:
  - {turn: 3, match: 'P\(V\(1, do Face\(3\.1416\) then 2\)'}
  - {turn: 3, match: 'Move\(0, -2, 0, 0\.5, 0\.5\)'}
  - {turn: 4, match: 'Added step 3: say "in position"\.'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Face(3.1416) then 2),
  V(2, do Move(0, -2, 0, 0.5, 0.5) then 3)
  ::V(3, do Say("in position") then 4)
  ::V(4, end)
  ::nil)
tasks: []
