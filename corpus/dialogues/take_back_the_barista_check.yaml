name: take back the barista check
tags: [act_undo, if]
world: office
turns:
  - "go to the kitchen"
  - "if you see the barista, say hi, otherwise say nobody"
  - "take that back"
  - "take a photo"
  - "that's it"
replies:
  - {turn: 3, match: 'Undone: took out step'}
  - {turn: 4, match: 'Added step 2: take a photo'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
