name: the drive to the wall should come first
tags: [act_move, until]
world: office
turns:
  - "say here we go"
  - "drive until you hit the wall"
  - "turn around"
  - "the drive to the wall should come first"
  - "finished teaching"
replies:
  - {turn: 4, match: 'Moved step 2 \(move forward until something is within 0\.5 m\) before step 1'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
  V(2, do Say("here we go") then 3)
  ::V(3, do Move(0, 0, 3.1416, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
