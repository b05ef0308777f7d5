name: move the photo to the end
tags: [act_move, photo, position]
world: office
turns:
  - "take a photo"
  - "go to the lab"
  - "turn left"
  - "move the photo to the end"
  - "done"
replies:
  - {turn: 4, match: 'Moved step 1 \(take a photo\)'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
