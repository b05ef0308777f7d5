name: ready wait start over
tags: [goto, say, wait, show_program]
world: office
turns:
  - "say ready, wait five seconds, and start over"
  - "show me the program"
program: |
  P(V(1, do Say("ready") then 2),
  V(2, do Wait(5) then 3)
  ::V(3, goto 1)
  ::nil)
