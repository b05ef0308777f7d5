name: everything for now at the wall
tags: [act_finish]
world: office
turns:
  - "head to the storeroom"
  - "drive until you hit the wall"
  - "say wall reached"
  - "that's everything for now"
replies:
  - {turn: 2, match: 'Added step 2: move forward until something is within 0\.5 m\.'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("storeroom") then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 3)
  ::V(3, do Say("wall reached") then 4)
  ::V(4, end)
  ::nil)
tasks: []
