name: run said as alright, do your thing
tags: [act_run, run, say]
world: office
turns:
  - "say hello number 5"
  - "that's it"
  - "alright, do your thing"
replies:
  - {turn: 3, match: '^terminated at the end\.'}
run:
  status: terminated
  said: ["hello number 5"]
program: |
  P(V(1, do Say("hello number 5") then 2),
  V(2, end)
  ::nil)
