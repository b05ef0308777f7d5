name: oops no undo the correction
tags: [act_undo, correction, move]
world: office
turns:
  - "move forward 2 metres"
  - "actually make that 3 metres"
  - "oops no, undo"
  - "turn left"
  - "finished"
replies:
  - {turn: 2, match: 'Changed step 1: move forward 2 m → move forward 3 m'}
  - {turn: 3, match: 'Undone: changed step 1 is back to'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
