name: five feet then pop round to the lab
tags: [reading, british, navigate, feet]
world: office
turns:
  - "go forward five feet"
  - "then pop round to the lab"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward 1\.52 m'}
  - {turn: 2, match: 'Added step 2: go to the lab'}
program: |
  P(V(1, do Move(1.524, 0, 0, 0.5, 0.5) then 2),
  V(2, do Navigate("lab") then 3)
  ::V(3, end)
  ::nil)
