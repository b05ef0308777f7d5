name: ok new one turn around and take a photo
tags: [reading, start_over, turn, photo]
world: office
turns:
  - "go to the kitchen"
  - "wait 5 seconds"
  - "okay, new one. turn around and take a photo"
  - "done"
replies:
  - {turn: 3, match: 'Started (over|a new task)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
