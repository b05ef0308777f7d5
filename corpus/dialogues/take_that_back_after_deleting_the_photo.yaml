name: take that back after deleting the photo
tags: [act_undo, act_delete, photo]
world: office
turns:
  - "go to the office"
  - "take a photo"
  - "say cheese"
  - "delete step 2"
  - "take that back"
  - "that's everything"
replies:
  - {turn: 4, match: 'Deleted step 2 \(take a photo\)'}
  - {turn: 5, match: 'Undone: deleted step 2 \(take a photo\) is back'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Say("cheese") then 4)
  ::V(4, end)
  ::nil)
