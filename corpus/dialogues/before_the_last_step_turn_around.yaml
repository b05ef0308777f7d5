name: before the last step turn around
tags: [act_insert, turn, position]
world: office
turns:
  - "go to the office"
  - "say goodbye"
  - "go to the charging dock"
  - "before the last step, turn around"
  - "thats the task"
replies:
  - {turn: 4, match: 'Inserted before step 3: turn 180° left'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Say("goodbye") then 3)
  ::V(3, do Move(0, 0, 3.1416, 0.5, 0.5) then 4)
  ::V(4, do Navigate("charging dock") then 5)
  ::V(5, end)
  ::nil)
