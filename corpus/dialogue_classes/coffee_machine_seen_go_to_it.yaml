name: coffee machine seen go to it
tags: [it_is_the_named_thing, if, visible, navigate, pronoun]
world: office
turns:
  - "go to the kitchen"
  - "if you see the coffee machine, go to it"
  - "otherwise say no coffee"
  - "done"
replies:
  - {turn: 2, match: 'What should I do if I don''t see the coffee machine\?'}
  - {turn: 3, match: '\(if I don''t see the coffee machine\): say "no coffee"'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, if Visible("coffee machine") then 3 else 4)
  ::V(3, do Navigate("coffee machine") then 5)
  ::V(4, do Say("no coffee") then 5)
  ::V(5, end)
  ::nil)
