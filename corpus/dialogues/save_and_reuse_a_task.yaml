# A task is saved by name, the slate wiped, and the name used in the next task (inlined).
name: save and reuse a task
tags: [named_task, reuse, navigate, photo, start_over, abilities, run]
world: office
turns:
  - "go to the hallway and take a picture"
  - "that's all"
  - "call this task check the hallway"
  - "start over"
  - "go to the kitchen"
  - "check the hallway"
  - "done"
  - "what can you do"
  - "go"
replies:
  - {turn: 3, match: 'Saved ''check the hallway'''}
  - {turn: 6, match: 'Using your task ''check the hallway''\.'}
  - {turn: 8, match: 'Tasks you taught me: check the hallway\.'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Navigate("hallway") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
tasks: ['check the hallway']
run:
  world: office
  status: terminated
  vertex: 4
  said: []
  photos: 1
  near: {landmark: "hallway", within: 0.5}
