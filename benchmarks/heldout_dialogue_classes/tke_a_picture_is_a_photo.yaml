name: tke a picture is a photo
tags: [repair_keeps_commands, typo, photo, turn]
world: office
turns:
  - "turn right"
  - "tke a picture"
  - "done"
replies:
  - {turn: 2, match: 'Added step 2: take a photo'}
  - {turn: 2, match: '^(?![\s\S]*move (forward|back))'}
program: |
  P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
