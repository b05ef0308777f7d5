name: at the very start face east
tags: [act_insert, face, position, feet]
world: office
turns:
  - "move forward 2 feet"
  - "take a picture"
  - "at the very start, face east"
  - "done"
replies:
  - {turn: 3, match: 'Inserted before step 1: face east'}
program: |
  P(V(1, do Face(0) then 2),
  V(2, do Move(0.6096, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
