name: spin until the shovel
tags: [do_until, visible, turn]
world: office
turns:
  - "spin until you notice the shovel"
  - "and then go to it"
  - "done"
program: |
  P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("shovel") then 2),
  V(2, do Navigate("shovel") then 3)
  ::V(3, end)
  ::nil)
