name: until the water bottle not the crate
tags: [act_correct, loop, turn]
world: office
turns:
  - "drive forward until you see the crate"
  - "sorry, until you see the water bottle"
  - "then turn around"
  - "ok you're done"
replies:
  - {turn: 2, match: 'Changed step 1: move forward until I see the crate → move forward until I see the water bottle'}
  - {turn: 3, match: 'Added step 2: turn 180° left \(turn around\)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("water bottle") then 2),
  V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
