name: delete a step nobody took
tags: [delete_step, turn]
world: office
turns:
  - "turn left"
  - "delete the photo"
  - "done"
replies:
  - {turn: 2, match: 'I can''t find a step like ''the photo'', so I changed nothing\.'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
