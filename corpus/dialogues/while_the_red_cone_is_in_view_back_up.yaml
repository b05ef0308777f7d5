name: while the red cone is in view back up
tags: [while, visible, move]
world: office
turns:
  - "while you see the red cone, back up one meter"
  - "done"
replies:
  - {turn: 1, match: 'Added steps 1\-2: as long as I see the red cone: move back 1 m\.'}
program: |
  P(V(1, if Visible("red cone") then 2 else 3),
  V(2, do Move(-1, 0, 0, 0.5, 0.5) then 1)
  ::V(3, end)
  ::nil)
