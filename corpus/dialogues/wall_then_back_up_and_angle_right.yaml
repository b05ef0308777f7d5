name: wall then back up and angle right
tags: [act_instruction, loop, move, turn]
world: office
turns:
  - "go forward until you hit the wall"
  - "back up two feet"
  - "turn right 45 degrees"
  - "ok we're done"
replies:
  - {turn: 1, match: 'Added step 1: move forward until something is within 0\.5 m'}
  - {turn: 2, match: 'Added step 2: move back 0\.61 m'}
  - {turn: 3, match: 'Added step 3: turn 45° right'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
  V(2, do Move(-0.6096, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Move(0, 0, -0.7854, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
