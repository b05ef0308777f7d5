name: what if not keep going
tags: [hole_else, if, visible, say, navigate]
world: office
turns:
  - "if you see the red cone say there it is"
  - "keep going"
  - "then go to the lab"
  - "done"
replies:
  - {turn: 1, match: 'What should I do if I don''t see the red cone\?'}
  - {turn: 2, match: 'All right: if I don''t see the red cone, I''ll just go on\.'}
program: |
  P(V(1, if Visible("red cone") then 2 else 3),
  V(2, do Say("there it is") then 3)
  ::V(3, do Navigate("lab") then 4)
  ::V(4, end)
  ::nil)
