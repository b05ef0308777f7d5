name: snap a phot of the hallway
tags: [repair_keeps_commands, typo, photo]
world: office
turns:
  - "go to the hallway"
  - "snap a phot"
  - "done"
replies:
  - {turn: 2, match: 'Added step 2: take a photo'}
  - {turn: 2, match: '^(?![\s\S]*move (forward|back))'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
