name: the object on your left
tags: [noise, photo]
world: office
turns:
  - "take a picture of the object on your left"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: take a photo\.'}
program: |
  P(V(1, do Photo() then 2),
  V(2, end)
  ::nil)
