name: before three wait one second
tags: [act_insert, wait, terse]
world: office
turns:
  - "go to the crate"
  - "turn right"
  - "go to the door"
  - "before 3, wait 1 second"
  - "that's it"
replies:
  - {turn: 4, match: 'Inserted before step 3: wait 1 s'}
program: |
  P(V(1, do Navigate("crate") then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, do Wait(1) then 4)
  ::V(4, do Navigate("door") then 5)
  ::V(5, end)
  ::nil)
