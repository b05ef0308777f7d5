name: can you turn forty five right
tags: [do, turn, photo, noise, feet_degrees]
world: office
turns:
  - "can you turn forty five degrees to your right"
  - "and take a photo of what's in front of you"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: turn 45° right\.'}
  - {turn: 2, match: 'Added step 2: take a photo\.'}
program: |
  P(V(1, do Move(0, 0, -0.7854, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
