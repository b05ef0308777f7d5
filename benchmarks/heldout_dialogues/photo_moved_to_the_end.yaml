name: photo moved to the end
tags: [act_instruction, act_move, act_finish]
world: office
turns:
  - "take a photo"
  - "go to the storeroom"
  - "face west"
  - "move the photo to the end"
  - "ok finished"
replies:
  - {turn: 4, match: 'Moved step 1 \(take a photo\)'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("storeroom") then 2),
  V(2, do Face(3.1416) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
