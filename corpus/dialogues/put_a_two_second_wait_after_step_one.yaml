name: put a two second wait after step one
tags: [act_insert, wait]
world: office
turns:
  - "go to the kitchen"
  - "say lunch is ready"
  - "go to the office"
  - "put a two second wait after step 1"
  - "finished"
replies:
  - {turn: 4, match: 'Inserted after step 1: wait 2 s'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Wait(2) then 3)
  ::V(3, do Say("lunch is ready") then 4)
  ::V(4, do Navigate("office") then 5)
  ::V(5, end)
  ::nil)
