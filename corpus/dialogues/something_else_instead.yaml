name: something else instead
tags: [act_restart]
world: office
turns:
  - "go to the shovel"
  - "take a picture"
  - "let's do something else instead"
  - "go to the hard hats"
  - "say please wear a hard hat"
  - "that is all"
replies:
  - {turn: 3, match: 'Started (over|a new task)'}
  - {turn: 4, match: 'Added step 1: go to the hard hats\.'}
  - {turn: 5, match: 'Added step 2: say "please wear a hard hat"\.'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hard hats") then 2),
  V(2, do Say("please wear a hard hat") then 3)
  ::V(3, end)
  ::nil)
tasks: []
