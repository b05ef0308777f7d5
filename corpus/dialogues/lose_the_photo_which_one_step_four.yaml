name: lose the photo which one step four
tags: [act_ask, act_delete, photo]
world: office
turns:
  - "go to the lab"
  - "take a photo"
  - "go to the office"
  - "take a photo"
  - "lose the photo"
  - "step 4"
  - "done"
replies:
  - {turn: 5, match: 'Do you mean step 2 \(take a photo\) or step 4 \(take a photo\)\?'}
  - {turn: 6, match: 'Deleted step 4 \(take a photo\)'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("office") then 4)
  ::V(4, end)
  ::nil)
