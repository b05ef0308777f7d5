name: coffee machine photo then go to it
tags: [it_is_the_named_thing, aimed_photo, navigate, pronoun]
world: office
turns:
  - "go to the kitchen"
  - "take a photo of the coffee machine"
  - "then go to it"
  - "done"
replies:
  - {turn: 2, match: 'turn to face the coffee machine'}
  - {turn: 3, match: 'Added step 4: go to the coffee machine'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do LookAt("coffee machine") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Navigate("coffee machine") then 5)
  ::V(5, end)
  ::nil)
