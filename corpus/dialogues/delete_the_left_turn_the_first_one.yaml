name: delete the left turn the first one
tags: [delete_step, hole_step, turn, photo]
world: office
turns:
  - "turn left"
  - "take a picture"
  - "turn left"
  - "delete the left turn"
  - "the first one"
  - "done"
replies:
  - {turn: 4, match: 'Do you mean step 1 \(turn 90° left\) or step 3 \(turn 90° left\)\?'}
  - {turn: 5, match: 'Deleted step 1 \(turn 90° left\)\.'}
program: |
  P(V(1, do Photo() then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
