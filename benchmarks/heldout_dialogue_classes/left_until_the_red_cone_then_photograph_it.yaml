name: left until the red cone then photograph it
tags: [it_is_the_named_thing, do_until, visible, aimed_photo, pronoun]
world: office
turns:
  - "go to the hallway"
  - "turn left until you see the red cone, then photograph it"
  - "done"
replies:
  - {turn: 2, match: 'turn to face the red cone'}
  - {turn: 2, match: '^(?![\s\S]*face the hallway)'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("red cone") then 3)
  ::V(3, do LookAt("red cone") then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
