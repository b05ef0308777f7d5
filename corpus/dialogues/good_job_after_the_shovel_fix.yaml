name: good job after the shovel fix
tags: [act_smalltalk, act_correct, navigate, face]
world: office
turns:
  - "go to the crate"
  - "no, the shovel"
  - "good job"
  - "then face south"
  - "we're all set"
replies:
  - {turn: 2, match: 'Changed step 1: go to the crate → go to the shovel'}
  - {turn: 3, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 4, match: 'Added step 2: face south'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("shovel") then 2),
  V(2, do Face(-1.5708) then 3)
  ::V(3, end)
  ::nil)
