name: delete the left turn step three
tags: [delete_step, hole_step, turn, photo]
world: office
turns:
  - "turn left"
  - "take a picture"
  - "turn left"
  - "delete the left turn"
  - "step 3"
  - "done"
replies:
  - {turn: 5, match: 'Deleted step 3 \(turn 90° left\)\.'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
