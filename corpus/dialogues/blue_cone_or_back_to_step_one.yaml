name: blue cone or back to step one
tags: [if, visible, goto, navigate, turn]
world: office
turns:
  - "turn right forty-five degrees. if you see the blue cone, go to it. otherwise go back to step one."
  - "done"
program: |
  P(V(1, do Move(0, 0, -0.7854, 0.5, 0.5) then 2),
  V(2, if Visible("blue cone") then 4 else 3)
  ::V(3, goto 1)
  ::V(4, do Navigate("blue cone") then 5)
  ::V(5, end)
  ::nil)
