name: the face south bit goes at the end
tags: [act_move, face, feet, degrees]
world: office
turns:
  - "face south"
  - "move forward 3 feet"
  - "turn left 30 degrees"
  - "take a photo"
  - "say cheers"
  - "the face south bit goes at the end"
  - "that's the task"
replies:
  - {turn: 6, match: 'Moved step 1 \(face south\)'}
program: |
  P(V(1, do Move(0.9144, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 0.5236, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Say("cheers") then 5)
  ::V(5, do Face(-1.5708) then 6)
  ::V(6, end)
  ::nil)
