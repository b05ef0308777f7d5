name: wiat five seconds
tags: [repair_keeps_commands, typo, wait, say]
world: office
turns:
  - "wiat five seconds"
  - "then say ok"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: wait 5 s'}
program: |
  P(V(1, do Wait(5) then 2),
  V(2, do Say("ok") then 3)
  ::V(3, end)
  ::nil)
