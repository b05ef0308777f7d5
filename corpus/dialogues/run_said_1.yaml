name: run said as try it out now
tags: [act_run, run, say]
world: office
turns:
  - "say hello number 1"
  - "that's it"
  - "try it out now"
replies:
  - {turn: 3, match: '^terminated at the end\.'}
run:
  status: terminated
  said: ["hello number 1"]
program: |
  P(V(1, do Say("hello number 1") then 2),
  V(2, end)
  ::nil)
