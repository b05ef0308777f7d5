# found by teaching in igl chat: the words before a saved task's name are steps of their own
name: steps of their own before a saved task
tags: [act_use_task, act_save, act_delete, navigate, photo]
world: office
turns:
  - "okay so first head over to the lab please"
  - "then um snap a pic of the crate"
  - "hmm no, the shovel"
  - "call it lab check"
  - "go to the kitchen and then do the lab check"
  - "lose the photo"
  - "that's everything, thanks"
replies:
  - {turn: 3, match: '^Changed step 2: turn to face the crate → turn to face the shovel\.'}
  - {turn: 5, match: '^Using your task ''lab check''\. Added steps 1-4: go to the kitchen; go to the lab; turn to face the shovel; take a photo\.'}
  - {turn: 6, match: '^Deleted step 4 \(take a photo\)\.'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Navigate("lab") then 3)
  ::V(3, do LookAt("shovel") then 4)
  ::V(4, end)
  ::nil)
tasks: [lab check]
