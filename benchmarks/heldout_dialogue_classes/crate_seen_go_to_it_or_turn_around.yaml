name: crate seen go to it or turn around
tags: [it_is_the_named_thing, if, visible, navigate, pronoun]
world: office
turns:
  - "go to the office"
  - "if you can see the crate, go to it"
  - "if not, turn around"
  - "that's it"
replies:
  - {turn: 3, match: '\(if I don''t see the crate\): turn 180° left'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, if Visible("crate") then 3 else 4)
  ::V(3, do Navigate("crate") then 5)
  ::V(4, do Move(0, 0, 3.1416, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
