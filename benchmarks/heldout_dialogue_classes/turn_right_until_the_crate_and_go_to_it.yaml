name: turn right until the crate and go to it
tags: [it_is_the_named_thing, do_until, visible, navigate, pronoun]
world: office
turns:
  - "go to the hallway"
  - "turn right until you see the crate and go to it"
  - "done"
replies:
  - {turn: 2, match: 'go to the crate'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Move(0, 0, -0.2618, 0.5, 0.5) until Visible("crate") then 3)
  ::V(3, do Navigate("crate") then 4)
  ::V(4, end)
  ::nil)
