name: north and south pictures
tags: [do, face, photo]
world: office
turns:
  - "turn north"
  - "take a picture"
  - "turn south"
  - "take a picture"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: face north\.'}
  - {turn: 3, match: 'Added step 3: face south\.'}
program: |
  P(V(1, do Face(1.5708) then 2),
  V(2, do Photo() then 3)
  ::V(3, do Face(-1.5708) then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
