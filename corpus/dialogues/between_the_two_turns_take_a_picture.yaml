name: between the two turns take a picture
tags: [act_insert, photo, turn]
world: office
turns:
  - "turn left"
  - "turn right"
  - "go forward 1 metre"
  - "between the two turns take a picture"
  - "that's the task"
replies:
  - {turn: 4, match: 'Inserted (after step 1|before step 2): take a photo'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
  ::V(4, do Move(1, 0, 0, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
