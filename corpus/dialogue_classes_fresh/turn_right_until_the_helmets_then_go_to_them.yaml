# "them" is the helmets (the hard hats), not the lab.
name: turn right until the helmets then go to them
tags: [it_is_the_named_thing, do_until, visible, navigate, pronoun, alias]
world: office
turns:
  - "go to the lab"
  - "turn right until you see the helmets, then go to them"
  - "that's all"
replies:
  - {turn: 2, match: 'go to the hard hats'}
  - {turn: 2, match: '^(?![\s\S]*go to the lab)'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Move(0, 0, -0.2618, 0.5, 0.5) until Visible("hard hats") then 3)
  ::V(3, do Navigate("hard hats") then 4)
  ::V(4, end)
  ::nil)
