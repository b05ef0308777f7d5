name: first the lab then a photo
tags: [do, navigate, photo]
world: office
turns:
  - "first go to the lab, then take a photo"
  - "done"
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
