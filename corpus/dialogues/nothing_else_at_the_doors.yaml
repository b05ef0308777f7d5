name: nothing else at the doors
tags: [act_finish]
world: office
turns:
  - "go to the door"
  - "take a photo"
  - "go to the lab door"
  - "nothing else"
replies:
  - {turn: 3, match: 'Added step 3: go to the lab door\.'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("door") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("lab door") then 4)
  ::V(4, end)
  ::nil)
tasks: []
