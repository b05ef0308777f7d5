name: sure add four meters
tags: [act_yes_no, move]
world: office
turns:
  - "go to the lab"
  - "say hi"
  - "four meters"
  - "sure"
  - "done"
replies:
  - {turn: 3, match: '^Should I add move forward 4 m as a new step\?$'}
  - {turn: 4, match: '^Added step 3: move forward 4 m\.'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Say("hi") then 3)
  ::V(3, do Move(4, 0, 0, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
