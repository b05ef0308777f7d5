name: photo of the red cone then go to it
tags: [it_is_the_named_thing, aimed_photo, navigate, pronoun]
world: office
turns:
  - "go to the hallway"
  - "take a picture of the red cone and then go to it"
  - "done"
replies:
  - {turn: 2, match: 'go to the red cone'}
  - {turn: 2, match: '^(?![\s\S]*go to the hallway)'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do LookAt("red cone") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Navigate("red cone") then 5)
  ::V(5, end)
  ::nil)
