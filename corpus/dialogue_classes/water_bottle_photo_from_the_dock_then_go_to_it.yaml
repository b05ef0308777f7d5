name: water bottle photo from the dock then go to it
tags: [it_is_the_named_thing, aimed_photo, navigate, pronoun]
world: office
turns:
  - "go to the charging dock"
  - "take a picture of the water bottle, then go to it"
  - "done"
replies:
  - {turn: 2, match: 'go to the water bottle'}
  - {turn: 2, match: '^(?![\s\S]*go to the charging dock)'}
program: |
  P(V(1, do Navigate("charging dock") then 2),
  V(2, do LookAt("water bottle") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Navigate("water bottle") then 5)
  ::V(5, end)
  ::nil)
