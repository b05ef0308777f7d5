name: blue cone then take a pciture
tags: [repair_keeps_commands, typo, photo, navigate]
world: office
turns:
  - "go to the blue cone"
  - "take a pciture"
  - "done"
replies:
  - {turn: 2, match: 'Added step 2: take a photo'}
  - {turn: 2, match: '^(?![\s\S]*move (forward|back))'}
program: |
  P(V(1, do Navigate("blue cone") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
