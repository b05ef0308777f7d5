name: before the photo face north
tags: [act_insert, face, photo]
world: office
turns:
  - "move forward 2 metres"
  - "take a photo"
  - "wait 3 seconds"
  - "before the photo face north"
  - "done"
replies:
  - {turn: 4, match: 'Inserted before step 2: face north'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, do Face(1.5708) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Wait(3) then 5)
  ::V(5, end)
  ::nil)
