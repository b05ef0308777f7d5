name: put the picture at the start then go on
tags: [act_move, photo, navigate]
world: office
turns:
  - "go to the kitchen"
  - "take a picture"
  - "put the picture at the start"
  - "then go to the office"
  - "that's all"
replies:
  - {turn: 3, match: 'Moved step 2 \(take a photo\) before step 1'}
  - {turn: 4, match: 'Added step 3: go to the office'}
program: |
  P(V(1, do Photo() then 2),
  V(2, do Navigate("kitchen") then 3)
  ::V(3, do Navigate("office") then 4)
  ::V(4, end)
  ::nil)
