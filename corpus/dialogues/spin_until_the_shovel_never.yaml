# The shovel is in the lab, behind the hallway wall: spinning never shows it and the run ends on the 300 s budget.
name: spin until the shovel never
tags: [run, do_until, visible, turn]
world: office
turns:
  - "keep turning until you see the shovel"
  - "done"
  - "go"
program: |
  P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("shovel") then 2),
  V(2, end)
  ::nil)
run:
  world: office
  status: budget
  vertex: 1
  said: []
  photos: 0
