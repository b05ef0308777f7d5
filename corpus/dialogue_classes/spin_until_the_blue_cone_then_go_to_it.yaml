name: spin until the blue cone then go to it
tags: [it_is_the_named_thing, do_until, visible, navigate, pronoun]
world: office
turns:
  - "go to the lab"
  - "spin until you notice the blue cone and then go to it"
  - "done"
replies:
  - {turn: 2, match: 'go to the blue cone'}
  - {turn: 2, match: '^(?![\s\S]*go to the lab)'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("blue cone") then 3)
  ::V(3, do Navigate("blue cone") then 4)
  ::V(4, end)
  ::nil)
