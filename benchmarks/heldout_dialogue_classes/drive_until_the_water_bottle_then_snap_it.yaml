name: drive until the water bottle then snap it
tags: [it_is_the_named_thing, do_until, visible, aimed_photo, pronoun]
world: office
turns:
  - "go to the office"
  - "drive forward until you see the water bottle, then snap a picture of it"
  - "done"
replies:
  - {turn: 2, match: 'turn to face the water bottle'}
  - {turn: 2, match: '^(?![\s\S]*face the office)'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) until Visible("water bottle") then 3)
  ::V(3, do LookAt("water bottle") then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
