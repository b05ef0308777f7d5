name: move the second photo to right after step three
tags: [act_move, photo, ordinal]
world: office
turns:
  - "go to the crate"
  - "take a photo"
  - "go to the shovel"
  - "wait 2 seconds"
  - "take a photo"
  - "move the second photo to right after step 3"
  - "done"
replies:
  - {turn: 6, match: 'Moved step 5 \(take a photo\) after step 3'}
program: |
  P(V(1, do Navigate("crate") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("shovel") then 4)
  ::V(4, do Photo() then 5)
  ::V(5, do Wait(2) then 6)
  ::V(6, end)
  ::nil)
