name: turn left until the crate shows
tags: [while, visible, turn]
world: office
turns:
  - "while you don't see the crate, turn left twenty degrees"
  - "done"
program: |
  P(V(1, if Visible("crate") then 3 else 2),
  V(2, do Move(0, 0, 0.3491, 0.5, 0.5) then 1)
  ::V(3, end)
  ::nil)
