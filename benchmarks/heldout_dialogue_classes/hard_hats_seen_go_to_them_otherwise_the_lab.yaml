name: hard hats seen go to them otherwise the lab
tags: [it_is_the_named_thing, if, visible, navigate, pronoun]
world: office
turns:
  - "go to the hallway"
  - "if you see the hard hats, go to them, otherwise go to the lab"
  - "done"
replies:
  - {turn: 2, match: 'go to the hard hats'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, if Visible("hard hats") then 3 else 4)
  ::V(3, do Navigate("hard hats") then 5)
  ::V(4, do Navigate("lab") then 5)
  ::V(5, end)
  ::nil)
