name: semicolons
tags: [noise, photo, turn]
world: office
turns:
  - "take a picture; turn left; take a picture"
  - "done"
replies:
  - {turn: 1, match: 'Added steps 1\-3: take a photo; turn 90° left; take a photo\.'}
program: |
  P(V(1, do Photo() then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
