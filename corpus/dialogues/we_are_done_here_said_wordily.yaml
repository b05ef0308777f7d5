name: we are done here said wordily
tags: [act_finish]
world: office
turns:
  - "alright, so first I'd like you to go to the kitchen"
  - "when you get there, take a picture"
  - "and then come back to the office"
  - "I think we're done here"
replies:
  - {turn: 1, match: 'Added step 1: go to the kitchen\.'}
  - {turn: 3, match: 'Added step 3: go to the office\.'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("office") then 4)
  ::V(4, end)
  ::nil)
tasks: []
