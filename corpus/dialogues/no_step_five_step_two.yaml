name: no step five step two
tags: [hole_step, goto, say, wait]
world: office
turns:
  - "say hello"
  - "wait two seconds"
  - "go back to step five"
  - "step two"
program: |
  P(V(1, do Say("hello") then 2),
  V(2, do Wait(2) then 3)
  ::V(3, goto 2)
  ::nil)
