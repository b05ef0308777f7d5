name: turn rihgt ninety
tags: [repair_keeps_commands, typo, turn, move]
world: office
turns:
  - "go forward 2 metres"
  - "turn rihgt"
  - "done"
replies:
  - {turn: 2, match: 'Added step 2: turn 90° right'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
