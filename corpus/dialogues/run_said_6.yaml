name: run said as go go go
tags: [act_run, run, say]
world: office
turns:
  - "say hello number 6"
  - "that's it"
  - "go go go"
replies:
  - {turn: 3, match: '^terminated at the end\.'}
run:
  status: terminated
  said: ["hello number 6"]
program: |
  P(V(1, do Say("hello number 6") then 2),
  V(2, end)
  ::nil)
