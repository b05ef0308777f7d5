name: run said as ok run the task
tags: [act_run, run, say]
world: office
turns:
  - "say hello number 2"
  - "that's it"
  - "ok run the task"
replies:
  - {turn: 3, match: '^terminated at the end\.'}
run:
  status: terminated
  said: ["hello number 2"]
program: |
  P(V(1, do Say("hello number 2") then 2),
  V(2, end)
  ::nil)
