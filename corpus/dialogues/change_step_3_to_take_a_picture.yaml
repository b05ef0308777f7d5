name: change step 3 to take a picture
tags: [change_step, turn, move, photo]
world: office
turns:
  - "turn left"
  - "go forward two meters"
  - "turn right"
  - "change step 3 to take a picture"
  - "done"
replies:
  - {turn: 4, match: 'Replaced step 3: turn 90° right → take a photo\.'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Move(2, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
