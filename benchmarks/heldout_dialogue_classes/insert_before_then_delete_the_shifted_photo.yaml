name: insert before then delete the shifted photo
tags: [numbering_and_replies, act_insert, act_delete, renumber]
world: office
turns:
  - "go to the lab"
  - "take a photo"
  - "insert a wait of 2 seconds before step 2"
  - "delete step 3"
  - "done"
replies:
  - {turn: 3, match: 'Inserted before step 2: wait 2 s'}
  - {turn: 4, match: 'Deleted step 3 \(take a photo\)'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Wait(2) then 3)
  ::V(3, end)
  ::nil)
