name: name it and use it twice
tags: [named_task, reuse, move, turn]
world: office
turns:
  - "go forward one meter and turn left"
  - "done"
  - "name it corner"
  - "start over"
  - "corner"
  - "corner"
  - "done"
replies:
  - {turn: 6, match: 'Using your task ''corner''\.'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 4)
  ::V(4, do Move(0, 0, 1.5708, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
tasks: ['corner']
