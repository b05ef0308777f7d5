name: take a pictur please
tags: [repair_keeps_commands, typo, photo, polite, fillers]
world: office
turns:
  - "go to the office"
  - "um, take a pictur please"
  - "that's all"
replies:
  - {turn: 2, match: 'Added step 2: take a photo'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
