name: change the wait to ten seconds
tags: [act_replace, wait]
world: office
turns:
  - "go to the coffee machine"
  - "wait 3 seconds"
  - "say enjoy your coffee"
  - "go to the office"
  - "change the wait to ten seconds"
  - "done"
replies:
  - {turn: 5, match: '(Replaced|Changed) step 2: wait 3 s → wait 10 s'}
program: |
  P(V(1, do Navigate("coffee machine") then 2),
  V(2, do Wait(10) then 3)
  ::V(3, do Say("enjoy your coffee") then 4)
  ::V(4, do Navigate("office") then 5)
  ::V(5, end)
  ::nil)
