name: whilst not at the dock a foot at a time
tags: [reading, whilst, while, british, feet]
world: office
turns:
  - "whilst you're not at the charging dock, go forward one foot"
  - "done"
replies:
  - {turn: 2, match: 'Done: that is the whole task'}
program: |
  P(V(1, if Stop(0.5, "charging dock") then 3 else 2),
  V(2, do Move(0.3048, 0, 0, 0.5, 0.5) then 1)
  ::V(3, end)
  ::nil)
