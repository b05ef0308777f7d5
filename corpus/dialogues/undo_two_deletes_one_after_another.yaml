name: undo two deletes one after another
tags: [act_undo, act_delete, several, photo]
world: office
turns:
  - "go to the red cone"
  - "take a photo"
  - "go to the blue cone"
  - "take a photo"
  - "delete step 2"
  - "delete step 3"
  - "undo"
  - "undo again"
  - "done"
replies:
  - {turn: 5, match: 'Deleted step 2 \(take a photo\)'}
  - {turn: 6, match: 'Deleted step 3 \(take a photo\)'}
  - {turn: 7, match: 'Undone: deleted step 3 \(take a photo\) is back'}
  - {turn: 8, match: 'Undone: deleted step 2 \(take a photo\) is back'}
program: |
  P(V(1, do Navigate("red cone") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("blue cone") then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
