name: put the turn after going to the kitchen
tags: [act_move, turn, navigate]
world: office
turns:
  - "turn right 90 degrees"
  - "go to the kitchen"
  - "say coffee time"
  - "put the turn after going to the kitchen"
  - "done, thanks"
replies:
  - {turn: 4, match: 'Moved step 1 \(turn 90° right\) after step 2'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, do Say("coffee time") then 4)
  ::V(4, end)
  ::nil)
