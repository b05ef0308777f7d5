name: photo of the hard hats then go to them
tags: [it_is_the_named_thing, aimed_photo, navigate, pronoun, polite]
world: office
turns:
  - "head to the lab please"
  - "take a photo of the hard hats, then go to them"
  - "done"
replies:
  - {turn: 2, match: 'go to the hard hats'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do LookAt("hard hats") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Navigate("hard hats") then 5)
  ::V(5, end)
  ::nil)
