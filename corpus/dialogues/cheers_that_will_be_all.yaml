name: cheers that will be all
tags: [act_finish]
world: office
turns:
  - "go to the red cone"
  - "take a photo"
  - "that'll be all, cheers"
replies:
  - {turn: 1, match: 'Added step 1: go to the red cone\.'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("red cone") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
tasks: []
