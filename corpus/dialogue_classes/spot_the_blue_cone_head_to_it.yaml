name: spot the blue cone head to it
tags: [it_is_the_named_thing, if, visible, navigate, pronoun, fillers]
world: office
turns:
  - "go to the lab"
  - "uh, if you spot the blue cone, head to it"
  - "otherwise just say no cone"
  - "done"
replies:
  - {turn: 3, match: '\(if I don''t see the blue cone\): say "no cone"'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, if Visible("blue cone") then 3 else 4)
  ::V(3, do Navigate("blue cone") then 5)
  ::V(4, do Say("no cone") then 5)
  ::V(5, end)
  ::nil)
