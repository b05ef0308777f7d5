name: all done thanks
tags: [act_finish]
world: office
turns:
  - "go to the blue cone"
  - "turn right 45 degrees"
  - "snap a pic"
  - "all done, thanks"
replies:
  - {turn: 2, match: 'Added step 2: turn 45° right\.'}
  - {turn: 3, match: 'Added step 3: take a photo\.'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("blue cone") then 2),
  V(2, do Move(0, 0, -0.7854, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
tasks: []
