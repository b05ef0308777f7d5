name: remember this as lab sweep
tags: [act_save]
world: office
turns:
  - "go to the lab"
  - "drive forward until you see the shovel"
  - "take a picture"
  - "remember this as lab sweep"
  - "face south"
  - "that's it"
replies:
  - {turn: 4, match: 'Saved ''lab sweep'''}
  - {turn: 4, match: 'started a new task'}
  - {turn: 5, match: 'Added step 1: face south\.'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Face(-1.5708) then 2),
  V(2, end)
  ::nil)
tasks: [lab sweep]
