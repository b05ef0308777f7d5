name: what can you do before a photo
tags: [act_help, photo, turn]
world: office
turns:
  - "what can you do?"
  - "ok, take a photo"
  - "then turn left"
  - "ok, you've got it all"
replies:
  - {turn: 1, match: 'I can move, turn, face a direction, go to a place, say something, take a picture and wait'}
  - {turn: 2, match: 'Added step 1: take a photo'}
  - {turn: 3, match: 'Added step 2: turn 90° left'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Photo() then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
