name: wall bump and back up
tags: [act_instruction, act_correct, act_finish]
world: office
turns:
  - "keep going forward till you hit a wall"
  - "back up 2 feet"
  - "turn left, no, right"
  - "finished"
replies:
  - {turn: 1, match: 'move forward until something is within 0\.5 m'}
  - {turn: 2, match: 'move back 0\.61 m'}
  - {turn: 3, match: 'turn 90° right'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
  V(2, do Move(-0.6096, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
