name: forget it
tags: [start_over, navigate, photo]
world: office
turns:
  - "go to the storeroom"
  - "forget it"
  - "take a picture"
  - "done"
replies:
  - {turn: 2, match: 'Undone: took out step 1 \(go to the storeroom\)\.'}
program: |
  P(V(1, do Photo() then 2),
  V(2, end)
  ::nil)
