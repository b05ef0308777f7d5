name: two saved tasks
tags: [named_task, reuse, abilities, say, photo, turn]
world: office
turns:
  - "say hello"
  - "done"
  - "save it as greet"
  - "start over"
  - "turn around and take a picture"
  - "done"
  - "save it as look behind"
  - "start over"
  - "greet"
  - "look behind"
  - "greet"
  - "done"
  - "what can you do"
replies:
  - {turn: 9, match: 'Using your task ''greet''\.'}
  - {turn: 13, match: 'Tasks you taught me: greet, look behind\.'}
program: |
  P(V(1, do Say("hello") then 2),
  V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Say("hello") then 5)
  ::V(5, end)
  ::nil)
tasks: ['greet', 'look behind']
