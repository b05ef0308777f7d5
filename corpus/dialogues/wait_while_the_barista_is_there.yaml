name: wait while the barista is there
tags: [while, visible, wait]
world: office
turns:
  - "as long as you can see the barista, wait five seconds"
  - "done"
program: |
  P(V(1, if Visible("barista") then 2 else 3),
  V(2, do Wait(5) then 1)
  ::V(3, end)
  ::nil)
