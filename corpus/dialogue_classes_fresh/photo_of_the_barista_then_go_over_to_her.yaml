# "her" is the barista named in the same sentence, not the hallway.
name: photo of the barista then go over to her
tags: [it_is_the_named_thing, aimed_photo, navigate, pronoun]
world: office
turns:
  - "go to the hallway"
  - "take a picture of the barista and then go over to her"
  - "done"
replies:
  - {turn: 2, match: 'turn to face the barista'}
  - {turn: 2, match: 'go to the barista'}
  - {turn: 2, match: '^(?![\s\S]*go to the hallway)'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do LookAt("barista") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Navigate("barista") then 5)
  ::V(5, end)
  ::nil)
