name: after the wait back up three feet
tags: [act_insert, move, feet, wait]
world: office
turns:
  - "go to the coffee machine"
  - "wait 5 seconds"
  - "say here is your coffee"
  - "after the wait, back up 3 feet"
  - "ok, done"
replies:
  - {turn: 4, match: 'Inserted after step 2: move back 0\.91 m'}
program: |
  P(V(1, do Navigate("coffee machine") then 2),
  V(2, do Wait(5) then 3)
  ::V(3, do Move(-0.9144, 0, 0, 0.5, 0.5) then 4)
  ::V(4, do Say("here is your coffee") then 5)
  ::V(5, end)
  ::nil)
