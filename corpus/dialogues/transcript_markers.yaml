name: transcript markers
tags: [do, turn, photo, noise]
world: office
turns:
  - "[noise] turn left"
  - "<X: okay> take a picture"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: turn 90° left\.'}
  - {turn: 2, match: 'Added step 2: take a photo\.'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
