name: scratch number three
tags: [act_delete, turn, terse]
world: office
turns:
  - "go to the lab"
  - "take a photo"
  - "turn left"
  - "say bye"
  - "scratch number three"
  - "done"
replies:
  - {turn: 5, match: 'Deleted step 3 \(turn 90° left\)'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Say("bye") then 4)
  ::V(4, end)
  ::nil)
