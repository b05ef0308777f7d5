name: coffee machine seen photo it or nothing
tags: [it_is_the_named_thing, if, visible, photo, pronoun]
world: office
turns:
  - "go to the kitchen"
  - "if you see the coffee machine take a photo of it"
  - "nah nothing"
  - "done"
replies:
  - {turn: 2, match: '^(?![\s\S]*face the kitchen)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, if Visible("coffee machine") then 3 else 4)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
