name: hello or wait and start over
tags: [if, visible, goto, say, wait]
world: office
turns:
  - "if you see the barista, say hello. if not, wait ten seconds and start over."
  - "done"
program: |
  P(V(1, if Visible("barista") then 4 else 2),
  V(2, do Wait(10) then 3)
  ::V(3, goto 1)
  ::V(4, do Say("hello") then 5)
  ::V(5, end)
  ::nil)
