name: undo start over
tags: [undo, start_over, navigate]
world: office
turns:
  - "go to the lab"
  - "start over"
  - "undo"
  - "done"
replies:
  - {turn: 2, match: 'Started over; the task is empty\.'}
  - {turn: 3, match: 'Undone: started over\.'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, end)
  ::nil)
