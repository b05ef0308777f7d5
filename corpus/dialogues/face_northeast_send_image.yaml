name: face northeast send image
tags: [do, face, photo]
world: office
turns:
  - "turn northeast"
  - "send image"
  - "done"
program: |
  P(V(1, do Face(0.7854) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
