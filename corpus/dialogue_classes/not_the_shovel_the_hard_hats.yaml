name: not the shovel the hard hats
tags: [edits_change_not_add, aimed_photo, landmark]
world: office
turns:
  - "go to the lab"
  - "take a picture of the shovel"
  - "not the shovel, the hard hats"
  - "done"
replies:
  - {turn: 3, match: 'Changed step 2: turn to face the shovel → turn to face the hard hats'}
  - {turn: 3, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do LookAt("hard hats") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
