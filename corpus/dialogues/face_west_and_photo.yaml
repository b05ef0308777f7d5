name: face west and photo
tags: [do, face, photo]
world: office
turns:
  - "face west and take a photo"
  - "done"
replies:
  - {turn: 1, match: 'So far: Face west; Photo\.'}
program: |
  P(V(1, do Face(3.1416) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
