name: semicolons
tags: [noise, photo, turn]
world: office
turns:
  - "take a picture; turn left; take a picture"
  - "done"
replies:
  - {turn: 1, match: 'So far: Photo; Turn 90° left; Photo\.'}
program: |
  P(V(1, do Photo() then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
