name: double wait then goodbye
tags: [act_repeat, say, wait]
world: office
turns:
  - "say hello"
  - "wait 2 seconds"
  - "again please"
  - "say goodbye"
  - "task complete"
replies:
  - {turn: 3, match: 'Added step 3: wait 2 s'}
  - {turn: 4, match: 'Added step 4: say "goodbye"'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Say("hello") then 2),
  V(2, do Wait(2) then 3)
  ::V(3, do Wait(2) then 4)
  ::V(4, do Say("goodbye") then 5)
  ::V(5, end)
  ::nil)
