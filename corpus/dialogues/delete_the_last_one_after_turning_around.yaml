name: delete the last one after turning around
tags: [act_delete, position, face]
world: office
turns:
  - "face north"
  - "move forward 1 meter"
  - "take a picture"
  - "turn around"
  - "delete the last one"
  - "finished"
replies:
  - {turn: 5, match: 'Deleted step 4 \(turn 180° left'}
program: |
  P(V(1, do Face(1.5708) then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
