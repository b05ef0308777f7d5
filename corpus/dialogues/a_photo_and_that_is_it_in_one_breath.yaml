name: a photo and that is it in one breath
tags: [act_finish]
world: office
turns:
  - "face east"
  - "move forward 2 meters"
  - "take a photo and that's it"
replies:
  - {turn: 3, match: 'Added step 3: take a photo\.'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Face(0) then 2),
  V(2, do Move(2, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
tasks: []
