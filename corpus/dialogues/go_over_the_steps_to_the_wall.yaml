name: go over the steps to the wall
tags: [act_readback]
world: office
turns:
  - "drive until you hit the wall"
  - "wait 1 second"
  - "go over the steps for me"
  - "that's everything"
replies:
  - {turn: 3, match: '1\. Move forward until something is within 0\.5 m\.'}
  - {turn: 3, match: '2\. Wait 1 s\.'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
  V(2, do Wait(1) then 3)
  ::V(3, end)
  ::nil)
tasks: []
