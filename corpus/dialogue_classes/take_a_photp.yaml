name: take a photp
tags: [repair_keeps_commands, typo, photo, face]
world: office
turns:
  - "face north"
  - "take a photp"
  - "done"
replies:
  - {turn: 2, match: 'Added step 2: take a photo'}
program: |
  P(V(1, do Face(1.5708) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
