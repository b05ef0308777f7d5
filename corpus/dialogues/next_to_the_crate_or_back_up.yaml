name: next to the crate or back up
tags: [if, stop_cond, photo, move]
world: office
turns:
  - "if you're next to the crate take a picture, if not back up one meter"
  - "done"
program: |
  P(V(1, if Stop(0.5, "crate") then 2 else 3),
  V(2, do Photo() then 4)
  ::V(3, do Move(-1, 0, 0, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
