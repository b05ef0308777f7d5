name: not the crate the water bottle
tags: [edits_change_not_add, aimed_photo, landmark, fillers]
world: office
turns:
  - "take a picture of the crate"
  - "hmm no, not the crate, the water bottle"
  - "done"
replies:
  - {turn: 2, match: 'Changed step 1: turn to face the crate → turn to face the water bottle'}
  - {turn: 2, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, do LookAt("water bottle") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
