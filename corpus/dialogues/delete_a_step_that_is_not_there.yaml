name: delete a step that is not there
tags: [delete_step, turn]
world: office
turns:
  - "turn left"
  - "delete step 5"
  - "done"
replies:
  - {turn: 2, match: 'There is no step 5: the task has 1 step, so I changed nothing\.'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
