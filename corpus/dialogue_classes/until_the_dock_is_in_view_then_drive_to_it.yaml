name: until the dock is in view then drive to it
tags: [it_is_the_named_thing, do_until, visible, navigate, pronoun]
world: office
turns:
  - "go to the office"
  - "go forward until you can see the dock and then go to it"
  - "done"
replies:
  - {turn: 2, match: 'go to the charging dock'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) until Visible("charging dock") then 3)
  ::V(3, do Navigate("charging dock") then 4)
  ::V(4, end)
  ::nil)
