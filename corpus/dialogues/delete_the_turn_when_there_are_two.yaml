name: delete the turn when there are two
tags: [act_ask, act_delete, turn]
world: office
turns:
  - "turn left"
  - "go forward 2 metres"
  - "turn right"
  - "delete the turn"
  - "the second one"
  - "that's it"
replies:
  - {turn: 4, match: 'Do you mean step 1 \(turn 90° left\) or step 3 \(turn 90° right\)\?'}
  - {turn: 5, match: 'Deleted step 3 \(turn 90° right\)'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Move(2, 0, 0, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
