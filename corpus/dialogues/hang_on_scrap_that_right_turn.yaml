name: hang on scrap that right turn
tags: [act_undo, turn]
world: office
turns:
  - "go to the kitchen"
  - "turn right"
  - "hang on, scrap that"
  - "turn left"
  - "done"
replies:
  - {turn: 3, match: 'Undone: took out step 2 \(turn 90° right\)'}
  - {turn: 4, match: 'Added step 2: turn 90° left'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
