name: step one goes last
tags: [act_move, turn, terse]
world: office
turns:
  - "turn around"
  - "go to the storeroom"
  - "take a photo"
  - "step 1 goes last"
  - "done"
replies:
  - {turn: 4, match: 'Moved step 1 \(turn 180° left'}
program: |
  P(V(1, do Navigate("storeroom") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Move(0, 0, 3.1416, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
