name: the object on your left
tags: [noise, photo]
world: office
turns:
  - "take a picture of the object on your left"
  - "done"
replies:
  - {turn: 1, match: 'So far: Photo\.'}
program: |
  P(V(1, do Photo() then 2),
  V(2, end)
  ::nil)
