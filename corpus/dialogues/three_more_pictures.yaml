name: three more pictures
tags: [do, photo, numbers]
world: office
turns:
  - "take a picture, then do that three more times"
  - "done"
replies:
  - {turn: 1, match: 'Added steps 1\-4: take a photo; take a photo; take a photo; take a photo\.'}
program: |
  P(V(1, do Photo() then 2),
  V(2, do Photo() then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
