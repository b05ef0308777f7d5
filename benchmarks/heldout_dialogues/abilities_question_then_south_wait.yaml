name: abilities question then south wait
tags: [act_instruction, act_help, act_finish]
world: office
turns:
  - "which things are you able to do?"
  - "ok, face south"
  - "wait 5 s"
  - "that's it"
replies:
  - {turn: 1, match: 'I can move, turn'}
  - {turn: 2, match: 'Added step 1'}
  - {turn: 3, match: 'Added step 2: wait 5 s'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Face(-1.5708) then 2),
  V(2, do Wait(5) then 3)
  ::V(3, end)
  ::nil)
