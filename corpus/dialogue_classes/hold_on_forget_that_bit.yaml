# "forget that bit" takes back the last words (the right turn) and adds nothing.
name: hold on forget that bit
tags: [reading, undo, british]
world: office
turns:
  - "go to the lab"
  - "turn right"
  - "hold on, forget that bit"
  - "take a photo"
  - "done"
replies:
  - {turn: 3, match: '^(?![\s\S]*Added)'}
  - {turn: 3, match: 'Undone'}
  - {turn: 4, match: 'Added step 2: take a photo'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
