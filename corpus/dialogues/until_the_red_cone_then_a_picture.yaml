# The red cone is in plain view from the start, so the DoUntil ends at once and the photo is taken where the robot stands.
name: until the red cone then a picture
tags: [do_until, visible, photo, run]
world: office
turns:
  - "uh go forward until you see the red cone"
  - "then um take a picture"
  - "that's it"
  - "go"
replies:
  - {turn: 1, match: 'Added step 1: move forward until I see the red cone\.'}
  - {turn: 4, match: 'terminated at the end'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("red cone") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 3
  said: []
  photos: 1
  near: {point: [1.5, 5.25], within: 0.2}
