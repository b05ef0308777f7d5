name: go back to step one as its own turn
tags: [goto, photo, turn]
world: office
turns:
  - "take a picture"
  - "turn left 90 degrees"
  - "go back to step one"
program: |
  P(V(1, do Photo() then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, goto 1)
  ::nil)
