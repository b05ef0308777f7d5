# "her" is the barista named in the same sentence, not the kitchen the robot went to.
name: barista photo after the kitchen
tags: [it_is_the_named_thing, if, visible, photo, pronoun]
world: office
turns:
  - "go to the kitchen"
  - "if you see the barista, take a picture of her"
  - "nothing"
  - "done"
replies:
  - {turn: 2, match: 'What should I do if I don''t see the barista\?'}
  - {turn: 2, match: '^(?![\s\S]*face the kitchen)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, if Visible("barista") then 3 else 4)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
