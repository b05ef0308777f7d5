name: run said as run it then
tags: [act_run, run, say]
world: office
turns:
  - "say hello number 4"
  - "that's it"
  - "run it then"
replies:
  - {turn: 3, match: '^terminated at the end\.'}
run:
  status: terminated
  said: ["hello number 4"]
program: |
  P(V(1, do Say("hello number 4") then 2),
  V(2, end)
  ::nil)
