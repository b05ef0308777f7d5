name: run said as execute please
tags: [act_run, run, say]
world: office
turns:
  - "say hello number 3"
  - "that's it"
  - "execute please"
replies:
  - {turn: 3, match: '^terminated at the end\.'}
run:
  status: terminated
  said: ["hello number 3"]
program: |
  P(V(1, do Say("hello number 3") then 2),
  V(2, end)
  ::nil)
