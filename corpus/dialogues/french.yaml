name: french
tags: [bad_input, turn]
world: office
turns:
  - "tournez à gauche"
  - "turn left"
  - "done"
replies:
  - {turn: 1, match: 'That is not an instruction I can follow, so I changed nothing\.'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
