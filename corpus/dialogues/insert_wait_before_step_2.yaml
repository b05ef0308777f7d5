name: insert wait before step 2
tags: [insert_step, say, wait]
world: office
turns:
  - "say hello"
  - "say goodbye"
  - "insert wait three seconds before step 2"
  - "done"
replies:
  - {turn: 3, match: 'Inserted before step 2: wait 3 s\.'}
program: |
  P(V(1, do Say("hello") then 2),
  V(2, do Wait(3) then 3)
  ::V(3, do Say("goodbye") then 4)
  ::V(4, end)
  ::nil)
