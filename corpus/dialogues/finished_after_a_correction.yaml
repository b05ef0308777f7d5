name: finished after a correction
tags: [act_finish]
world: office
turns:
  - "go to the crate"
  - "turn left 30 degrees"
  - "no, 60 degrees"
  - "ok I'm finished"
replies:
  - {turn: 2, match: 'Added step 2: turn 30° left\.'}
  - {turn: 3, match: 'Changed step 2: turn 30° left → turn 60° left\.'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("crate") then 2),
  V(2, do Move(0, 0, 1.0472, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
tasks: []
