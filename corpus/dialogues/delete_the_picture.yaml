name: delete the picture
tags: [delete_step, photo, navigate]
world: office
turns:
  - "go to the lab"
  - "take a picture"
  - "go to the kitchen"
  - "delete the picture"
  - "done"
replies:
  - {turn: 4, match: 'Deleted step 2 \(take a photo\)\.'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Navigate("kitchen") then 3)
  ::V(3, end)
  ::nil)
