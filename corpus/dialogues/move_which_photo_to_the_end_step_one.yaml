name: move which photo to the end step one
tags: [act_ask, act_move, photo]
world: office
turns:
  - "take a photo"
  - "go to the crate"
  - "take a photo"
  - "go to the door"
  - "move the photo to the end"
  - "step 1"
  - "that's it"
replies:
  - {turn: 5, match: 'Do you mean step 1 \(take a photo\) or step 3 \(take a photo\)\?'}
  - {turn: 6, match: 'Moved step 1 \(take a photo\)'}
program: |
  P(V(1, do Navigate("crate") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("door") then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
