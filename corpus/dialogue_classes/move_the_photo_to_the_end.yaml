name: move the photo to the end
tags: [repair_keeps_commands, act_move, photo]
world: office
turns:
  - "take a photo"
  - "go to the lab"
  - "say all clear"
  - "move the photo to the end"
  - "done"
replies:
  - {turn: 4, match: 'Moved step 1 \(take a photo\)'}
  - {turn: 4, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Say("all clear") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
