name: excuse me wait thank you
tags: [do, say, wait]
world: office
turns:
  - "say excuse me"
  - "wait five seconds"
  - "say thank you very much"
  - "done"
replies:
  - {turn: 3, match: 'Added step 3: say "thank you very much"\.'}
program: |
  P(V(1, do Say("excuse me") then 2),
  V(2, do Wait(5) then 3)
  ::V(3, do Say("thank you very much") then 4)
  ::V(4, end)
  ::nil)
