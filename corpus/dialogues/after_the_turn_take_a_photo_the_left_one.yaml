name: after the turn take a photo the left one
tags: [act_ask, act_insert, turn, feet]
world: office
turns:
  - "turn left"
  - "go forward 3 feet"
  - "turn right"
  - "go forward 3 feet"
  - "after the turn, take a photo"
  - "the left one"
  - "ok done"
replies:
  - {turn: 5, match: 'Do you mean step 1 \(turn 90° left\) or step 3 \(turn 90° right\)\?'}
  - {turn: 6, match: 'Inserted after step 1: take a photo'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, do Move(0.9144, 0, 0, 0.5, 0.5) then 4)
  ::V(4, do Move(0, 0, -1.5708, 0.5, 0.5) then 5)
  ::V(5, do Move(0.9144, 0, 0, 0.5, 0.5) then 6)
  ::V(6, end)
  ::nil)
