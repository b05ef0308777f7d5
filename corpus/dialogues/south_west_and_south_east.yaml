name: south west and south east
tags: [do, face, photo]
world: office
turns:
  - "face south-west"
  - "take a photo facing south-east"
  - "done"
replies:
  - {turn: 2, match: 'Added steps 2\-3: face south\-east; take a photo\.'}
program: |
  P(V(1, do Face(-2.3562) then 2),
  V(2, do Face(-0.7854) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
