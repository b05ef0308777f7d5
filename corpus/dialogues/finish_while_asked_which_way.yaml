name: finish while asked which way
tags: [act_finish]
world: office
turns:
  - "go to the lab"
  - "then turn"
  - "we're done"
  - "right"
  - "ok, now we're done"
replies:
  - {turn: 2, match: 'Which way should I turn'}
  - {turn: 3, match: '(?i)which way'}
  - {turn: 3, match: '^(?![\s\S]*Done: that is the whole task)'}
  - {turn: 4, match: 'Step 2 is now: turn 90° right\.'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
tasks: []
