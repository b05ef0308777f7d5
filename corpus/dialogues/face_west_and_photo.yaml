name: face west and photo
tags: [do, face, photo]
world: office
turns:
  - "face west and take a photo"
  - "done"
replies:
  - {turn: 1, match: 'Added steps 1\-2: face west; take a photo\.'}
program: |
  P(V(1, do Face(3.1416) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
