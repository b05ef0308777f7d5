name: right sorry not left at 45
tags: [act_correct, turn, photo]
world: office
turns:
  - "turn left 45 degrees"
  - "right, sorry, not left"
  - "snap a pic"
  - "ok that's it"
replies:
  - {turn: 2, match: 'Changed step 1: turn 45° left → turn 45° right'}
  - {turn: 3, match: 'Added step 2: take a photo'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, -0.7854, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
