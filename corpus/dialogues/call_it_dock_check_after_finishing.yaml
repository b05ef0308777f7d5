name: call it dock check after finishing
tags: [act_save]
world: office
turns:
  - "go to the charging dock"
  - "take a photo"
  - "and that's it"
  - "call it dock check"
  - "go to the kitchen door"
  - "we're done"
replies:
  - {turn: 3, match: 'Done: that is the whole task'}
  - {turn: 4, match: 'Saved ''dock check'''}
  - {turn: 4, match: 'started a new task'}
  - {turn: 5, match: 'Added step 1: go to the kitchen door\.'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen door") then 2),
  V(2, end)
  ::nil)
tasks: [dock check]
