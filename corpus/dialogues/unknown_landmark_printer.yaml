name: unknown landmark printer
tags: [hole_landmark, navigate]
world: office
turns:
  - "go to the kitchen and then to the printer"
  - "uh the lab"
  - "done"
replies:
  - {turn: 1, match: 'I don''t know a printer here\.'}
  - {turn: 2, match: 'Step 2 is now: go to the lab\.'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Navigate("lab") then 3)
  ::V(3, end)
  ::nil)
