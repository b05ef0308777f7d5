name: read back distances given in feet
tags: [act_readback]
world: office
turns:
  - "back up 2 feet"
  - "turn left"
  - "go forward 3 feet"
  - "read it back"
  - "that's it"
replies:
  - {turn: 4, match: '1\. Move back 0\.61 m'}
  - {turn: 4, match: '2\. Turn 90° left\.'}
  - {turn: 4, match: '3\. Move forward 0\.91 m'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(-0.6096, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Move(0.9144, 0, 0, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
tasks: []
