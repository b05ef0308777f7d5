name: lab empty picture of it after the kitchen
tags: [it_is_the_named_thing, if, asked, photo, pronoun]
world: office
turns:
  - "go to the kitchen"
  - "if the lab is empty, take a picture of it"
  - "nothing"
  - "done"
replies:
  - {turn: 2, match: '^(?![\s\S]*face the kitchen)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, if Asked("is the lab empty?") then 3 else 4)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
