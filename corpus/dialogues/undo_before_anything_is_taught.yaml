name: undo before anything is taught
tags: [act_undo, nothing_to_undo]
world: office
turns:
  - "undo"
  - "go to the lab"
  - "take a photo"
  - "that's it"
replies:
  - {turn: 1, match: 'There is nothing to undo'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
