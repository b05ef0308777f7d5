name: go to the shovel and photograph it
tags: [it_is_the_named_thing, navigate, aimed_photo, pronoun]
world: office
turns:
  - "go to the lab"
  - "go to the shovel and take a photo of it"
  - "done"
replies:
  - {turn: 2, match: 'turn to face the shovel'}
  - {turn: 2, match: '^(?![\s\S]*face the lab)'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Navigate("shovel") then 3)
  ::V(3, do LookAt("shovel") then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
