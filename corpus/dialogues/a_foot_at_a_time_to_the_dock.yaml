name: a foot at a time to the dock
tags: [while, stop_cond, move, feet_degrees]
world: office
turns:
  - "while you're not at the charging dock, go forward one foot"
  - "done"
program: |
  P(V(1, if Stop(0.5, "charging dock") then 3 else 2),
  V(2, do Move(0.3048, 0, 0, 0.5, 0.5) then 1)
  ::V(3, end)
  ::nil)
