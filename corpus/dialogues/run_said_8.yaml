name: run said as let's test it
tags: [act_run, run, say]
world: office
turns:
  - "say hello number 8"
  - "that's it"
  - "let's test it"
replies:
  - {turn: 3, match: '^terminated at the end\.'}
run:
  status: terminated
  said: ["hello number 8"]
program: |
  P(V(1, do Say("hello number 8") then 2),
  V(2, end)
  ::nil)
