name: the hello should like be the very first thing
tags: [act_move, say, fillers]
world: office
turns:
  - "go to the door"
  - "wait 2 seconds"
  - "say hello"
  - "uh, the hello should, like, be the very first thing"
  - "yep that's it"
replies:
  - {turn: 4, match: 'Moved step 3 \(say "hello"\) before step 1'}
program: |
  P(V(1, do Say("hello") then 2),
  V(2, do Navigate("door") then 3)
  ::V(3, do Wait(2) then 4)
  ::V(4, end)
  ::nil)
