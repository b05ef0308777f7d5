name: actually undo that move
tags: [act_undo, act_move, turn]
world: office
turns:
  - "go to the hallway"
  - "turn left"
  - "say ready"
  - "move the turn to the end"
  - "actually, undo that"
  - "that's everything"
replies:
  - {turn: 4, match: 'Moved step 2 \(turn 90° left\)'}
  - {turn: 5, match: 'Undone: moved “turn 90° left” is back at step 2'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Say("ready") then 4)
  ::V(4, end)
  ::nil)
