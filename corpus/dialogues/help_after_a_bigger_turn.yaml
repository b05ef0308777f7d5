name: help after a bigger turn
tags: [act_help, act_correct, turn, photo]
world: office
turns:
  - "turn left 90 degrees"
  - "no, 120 degrees"
  - "what can you actually do?"
  - "ok take a photo"
  - "that's the whole job"
replies:
  - {turn: 2, match: 'Changed step 1: turn 90° left → turn 120° left'}
  - {turn: 3, match: 'I can move'}
  - {turn: 4, match: 'Added step 2: take a photo'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, 2.0944, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
