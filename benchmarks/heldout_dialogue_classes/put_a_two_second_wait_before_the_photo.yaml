name: put a two second wait before the photo
tags: [edits_change_not_add, insert, wait, photo]
world: office
turns:
  - "go to the lab"
  - "take a photo"
  - "put a 2 second wait before the photo"
  - "done"
replies:
  - {turn: 3, match: 'Inserted before step 2: wait 2 s'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Wait(2) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
