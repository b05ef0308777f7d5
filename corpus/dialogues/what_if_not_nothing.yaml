name: what if not nothing
tags: [hole_else, if, visible, photo]
world: office
turns:
  - "if you see the shovel take a picture"
  - "nothing"
  - "that's all"
replies:
  - {turn: 2, match: 'All right: if I don''t see the shovel, I''ll just go on\.'}
program: |
  P(V(1, if Visible("shovel") then 2 else 3),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
