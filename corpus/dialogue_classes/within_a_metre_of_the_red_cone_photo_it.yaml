name: within a metre of the red cone photo it
tags: [it_is_the_named_thing, do_until, stop_cond, aimed_photo, pronoun, british]
world: office
turns:
  - "go to the hallway"
  - "drive until you're within a metre of the red cone, then take a photo of it"
  - "done"
replies:
  - {turn: 2, match: 'turn to face the red cone'}
  - {turn: 2, match: '^(?![\s\S]*face the hallway)'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) until Stop(1, "red cone") then 3)
  ::V(3, do LookAt("red cone") then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
