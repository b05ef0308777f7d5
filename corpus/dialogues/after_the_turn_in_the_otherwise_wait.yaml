name: after the turn in the otherwise wait
tags: [act_insert, if, until, wait]
world: office
turns:
  - "drive until you see the crate"
  - "if you see the barista, say hi, otherwise turn left"
  - "take a picture"
  - "after the turn, wait 2 seconds"
  - "done"
replies:
  - {turn: 4, match: 'Inserted after step 4: wait 2 s'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("crate") then 2),
  V(2, if Visible("barista") then 3 else 4)
  ::V(3, do Say("hi") then 6)
  ::V(4, do Move(0, 0, 1.5708, 0.5, 0.5) then 5)
  ::V(5, do Wait(2) then 6)
  ::V(6, do Photo() then 7)
  ::V(7, end)
  ::nil)
