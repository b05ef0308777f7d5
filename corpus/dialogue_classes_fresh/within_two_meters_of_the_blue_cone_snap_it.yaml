# "it" is the blue cone, not the lab: the picture is aimed at the cone.
name: within two meters of the blue cone snap it
tags: [it_is_the_named_thing, do_until, stop_cond, aimed_photo, pronoun, american]
world: office
turns:
  - "go to the lab"
  - "drive forward until you're within two meters of the blue cone, then snap a picture of it"
  - "done"
replies:
  - {turn: 2, match: 'turn to face the blue cone'}
  - {turn: 2, match: '^(?![\s\S]*face the lab)'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) until Stop(2, "blue cone") then 3)
  ::V(3, do LookAt("blue cone") then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
