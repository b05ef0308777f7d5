name: lab and then you are done
tags: [navigate, end]
world: office
turns:
  - "drive to the lab and then you're done"
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, end)
  ::nil)
