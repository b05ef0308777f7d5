name: ok new one go to the kitchen
tags: [reading, start_over, navigate]
world: office
turns:
  - "go to the lab"
  - "take a photo"
  - "ok new one. go to the kitchen"
  - "done"
replies:
  - {turn: 3, match: 'Started (over|a new task)'}
  - {turn: 3, match: 'go to the kitchen'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, end)
  ::nil)
