name: drop the bit where you say hello
tags: [act_delete, say, fillers]
world: office
turns:
  - "um, go to the office"
  - "uh, say hello"
  - "and then, like, wait 2 seconds"
  - "and go to the hallway"
  - "hmm, actually drop the bit where you say hello"
  - "ok I think that's everything"
replies:
  - {turn: 5, match: 'Deleted step 2 \(say "hello"\)'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Wait(2) then 3)
  ::V(3, do Navigate("hallway") then 4)
  ::V(4, end)
  ::nil)
