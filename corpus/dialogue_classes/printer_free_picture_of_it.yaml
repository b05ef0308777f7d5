name: printer free picture of it
tags: [it_is_the_named_thing, if, asked, photo, pronoun]
world: office
turns:
  - "go to the office"
  - "if the printer is free, take a picture of it"
  - "nothing"
  - "done"
replies:
  - {turn: 2, match: '^(?![\s\S]*face the office)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, if Asked("is the printer free?") then 3 else 4)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
