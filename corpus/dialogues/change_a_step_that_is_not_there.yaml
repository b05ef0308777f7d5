name: change a step that is not there
tags: [change_step, turn]
world: office
turns:
  - "turn left"
  - "change step 3 to take a picture"
  - "done"
replies:
  - {turn: 2, match: 'There is no step 3: the task has 1 step, so I changed nothing\.'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
