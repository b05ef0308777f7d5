name: give me the program text
tags: [act_show]
world: office
turns:
  - "go to the charging dock"
  - "wait 10 seconds"
  - "give me the program text"
  - "that'll be all"
replies:
  - {turn: 3, match: 'P\(V\(1, '}
  - {turn: 3, match: 'Navigate\("charging dock"\)'}
  - {turn: 3, match: 'Wait\(10\)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("charging dock") then 2),
  V(2, do Wait(10) then 3)
  ::V(3, end)
  ::nil)
tasks: []
