name: turn left until the shovel and photo it
tags: [it_is_the_named_thing, do_until, visible, aimed_photo, pronoun]
world: office
turns:
  - "go to the lab"
  - "turn left until you see the shovel and take a photo of it"
  - "that's all"
replies:
  - {turn: 2, match: 'turn to face the shovel'}
  - {turn: 2, match: '^(?![\s\S]*face the lab)'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("shovel") then 3)
  ::V(3, do LookAt("shovel") then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
