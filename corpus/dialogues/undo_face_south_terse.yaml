name: undo face south terse
tags: [act_undo, face, terse]
world: office
turns:
  - "face north"
  - "face south"
  - "undo"
  - "forward 2 m"
  - "done"
replies:
  - {turn: 3, match: 'Undone: took out step 2 \(face south\)'}
program: |
  P(V(1, do Face(1.5708) then 2),
  V(2, do Move(2, 0, 0, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
