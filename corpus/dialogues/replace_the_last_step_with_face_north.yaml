name: replace the last step with face north
tags: [act_replace, position, face]
world: office
turns:
  - "go to the charging dock"
  - "wait 10 seconds"
  - "turn around"
  - "replace the last step with face north"
  - "ok done"
replies:
  - {turn: 4, match: 'Replaced step 3: turn 180° left.*→ face north'}
program: |
  P(V(1, do Navigate("charging dock") then 2),
  V(2, do Wait(10) then 3)
  ::V(3, do Face(1.5708) then 4)
  ::V(4, end)
  ::nil)
