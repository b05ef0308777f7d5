name: two inserts before step two and step one
tags: [act_insert, photo, wait]
world: office
turns:
  - "move forward 2 metres"
  - "turn right"
  - "put a photo before step 2"
  - "and put a 2 second wait before step 1"
  - "that's it"
replies:
  - {turn: 3, match: 'Inserted before step 2: take a photo'}
  - {turn: 4, match: 'Inserted before step 1: wait 2 s'}
program: |
  P(V(1, do Wait(2) then 2),
  V(2, do Move(2, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Move(0, 0, -1.5708, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
