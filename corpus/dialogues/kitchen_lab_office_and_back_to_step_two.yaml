name: kitchen lab office and back to step two
tags: [goto, navigate]
world: office
turns:
  - "go to the kitchen, then the lab, then the office, then go back to step 2"
  - "done"
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Navigate("lab") then 3)
  ::V(3, do Navigate("office") then 4)
  ::V(4, goto 2)
  ::nil)
