name: pauses and fillers
tags: [do, move, turn, noise, feet_degrees]
world: office
turns:
  - "uh move forward <pause 0.8> two feet"
  - "um and then uh turn left"
  - "that's all"
replies:
  - {turn: 1, match: 'Added step 1: move forward 0\.61 m\.'}
  - {turn: 2, match: 'Added step 2: turn 90° left\.'}
program: |
  P(V(1, do Move(0.6096, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
