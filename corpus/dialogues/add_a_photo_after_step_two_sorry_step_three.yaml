name: add a photo after step two sorry step three
tags: [act_insert, photo, self_correction, degrees]
world: office
turns:
  - "go forward 1 meter"
  - "turn left 45 degrees"
  - "go forward 1 meter"
  - "say over and out"
  - "add a photo after step 2, sorry, after step 3"
  - "done"
replies:
  - {turn: 5, match: 'Inserted after step 3: take a photo'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 0.7854, 0.5, 0.5) then 3)
  ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 4)
  ::V(4, do Photo() then 5)
  ::V(5, do Say("over and out") then 6)
  ::V(6, end)
  ::nil)
