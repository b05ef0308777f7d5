name: start over while asked how far
tags: [act_restart]
world: office
turns:
  - "move forward"
  - "actually, let's start over"
  - "turn around"
  - "take a picture"
  - "that's all"
replies:
  - {turn: 1, match: 'How far'}
  - {turn: 2, match: 'Started (over|a new task)'}
  - {turn: 3, match: 'Added step 1: turn 180° left'}
  - {turn: 4, match: 'Added step 2: take a photo\.'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
tasks: []
