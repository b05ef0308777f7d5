name: coffee world unknown landmark
tags: [hole_landmark, navigate]
world: coffee
turns:
  - "go to the kitchen"
  - "the counter"
  - "done"
replies:
  - {turn: 1, match: 'I don''t know a kitchen here\. I know: landmark\[1\], landmark\[2\], landmark\[3\], counter, coffee machine, café, home\.'}
program: |
  P(V(1, do Navigate("counter") then 2),
  V(2, end)
  ::nil)
