name: move forward 3 ft and then take a picture
tags: [do, move, photo, feet_degrees]
world: office
turns:
  - "move forward 3 ft and then take a picture"
  - "done"
program: |
  P(V(1, do Move(0.9144, 0, 0, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
