name: delte step two
tags: [repair_keeps_commands, typo, delete_step, photo]
world: office
turns:
  - "go to the lab"
  - "take a photo"
  - "turn left"
  - "delte step 2"
  - "done"
replies:
  - {turn: 4, match: 'Deleted step 2 \(take a photo\)'}
  - {turn: 4, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
