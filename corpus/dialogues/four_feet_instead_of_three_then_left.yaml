name: four feet instead of three then left
tags: [act_correct, move, turn]
world: office
turns:
  - "go forward three feet"
  - "four feet, not three"
  - "then turn left"
  - "that's all"
replies:
  - {turn: 2, match: 'Changed step 1: move forward 0\.91 m.* → move forward 1\.22 m'}
  - {turn: 3, match: 'Added step 2: turn 90° left'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1.2192, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
