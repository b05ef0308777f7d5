name: replace step two with a phot
tags: [repair_keeps_commands, typo, act_replace, photo, wait]
world: office
turns:
  - "go to the office"
  - "wait 3 seconds"
  - "replace step 2 with a phot"
  - "done"
replies:
  - {turn: 3, match: 'Replaced step 2: wait 3 s → take a photo'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
