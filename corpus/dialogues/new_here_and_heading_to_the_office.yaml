name: new here and heading to the office
tags: [act_help, navigate, face]
world: office
turns:
  - "i'm new here, what can you do?"
  - "alright, head to the office"
  - "and face east"
  - "that's my task done"
replies:
  - {turn: 1, match: 'I can move, turn'}
  - {turn: 2, match: 'Added step 1: go to the office'}
  - {turn: 3, match: 'Added step 2: face east'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Face(0) then 3)
  ::V(3, end)
  ::nil)
