name: so like if you see the barista
tags: [noise, if, visible, say, hole_else]
world: office
turns:
  - "so like, if you see the barista, um, say hello"
  - "nothing"
  - "done"
program: |
  P(V(1, if Visible("barista") then 2 else 3),
  V(2, do Say("hello") then 3)
  ::V(3, end)
  ::nil)
