name: misspelt landmark
tags: [hole_landmark, navigate]
world: office
turns:
  - "go to the blu cone"
  - "the blue cone"
  - "done"
program: |
  P(V(1, do Navigate("blue cone") then 2),
  V(2, end)
  ::nil)
