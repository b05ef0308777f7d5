name: make that sixty between photos
tags: [act_correct, photo, turn]
world: office
turns:
  - "take a photo"
  - "turn right 45 degrees"
  - "make that 60 degrees"
  - "take another photo"
  - "that's the end of it"
replies:
  - {turn: 3, match: 'Changed step 2: turn 45° right → turn 60° right'}
  - {turn: 4, match: 'Added step 3: take a photo'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Photo() then 2),
  V(2, do Move(0, 0, -1.0472, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
