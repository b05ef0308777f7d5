name: scrap it and face south
tags: [act_instruction, act_restart, act_finish]
world: office
turns:
  - "move forward 5 feet"
  - "say hi"
  - "scrap all that and start from scratch"
  - "face south"
  - "wait 1 second"
  - "ok done"
replies:
  - {turn: 3, match: 'Started over'}
  - {turn: 4, match: 'Added step 1'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Face(-1.5708) then 2),
  V(2, do Wait(1) then 3)
  ::V(3, end)
  ::nil)
