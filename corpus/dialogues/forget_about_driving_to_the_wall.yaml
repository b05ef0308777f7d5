name: forget about driving to the wall
tags: [act_delete, until]
world: office
turns:
  - "go to the hallway"
  - "drive until you hit the wall"
  - "turn right"
  - "say wall reached"
  - "forget about driving to the wall"
  - "done teaching"
replies:
  - {turn: 5, match: 'Deleted step 2 \(move forward until something is within 0\.5 m\)'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, do Say("wall reached") then 4)
  ::V(4, end)
  ::nil)
