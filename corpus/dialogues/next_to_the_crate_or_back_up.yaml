name: next to the crate or back up
tags: [if, stop_cond, photo, move]
world: office
turns:
  - "if you're next to the crate take a picture, if not back up one meter"
  - "done"
program: |
  P(V(1, if Stop(0.5, "crate") then 2 else 4),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::V(4, do Move(-1, 0, 0, 0.5, 0.5) then 3)
  ::nil)
