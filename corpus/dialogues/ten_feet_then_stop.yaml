name: ten feet then stop
tags: [do, move, end, feet_degrees]
world: office
turns:
  - "go forward ten feet"
  - "then stop"
replies:
  - {turn: 1, match: 'Added step 1: move forward 3\.05 m\.'}
  - {turn: 2, match: 'Done: that is the whole task \(1 step\)\.'}
program: |
  P(V(1, do Move(3.048, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
