name: change step two to wait
tags: [change_step, say, wait, numbers]
world: office
turns:
  - "say hello"
  - "say goodbye"
  - "change step two to wait ten seconds"
  - "done"
replies:
  - {turn: 3, match: 'Replaced step 2: say "goodbye" → wait 10 s\.'}
program: |
  P(V(1, do Say("hello") then 2),
  V(2, do Wait(10) then 3)
  ::V(3, end)
  ::nil)
