name: run said as could you run it for me please
tags: [act_run, run, say]
world: office
turns:
  - "say hello number 7"
  - "that's it"
  - "could you run it for me please"
replies:
  - {turn: 3, match: '^terminated at the end\.'}
run:
  status: terminated
  said: ["hello number 7"]
program: |
  P(V(1, do Say("hello number 7") then 2),
  V(2, end)
  ::nil)
