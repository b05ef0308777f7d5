name: seventy five degrees
tags: [numbers, turn, feet_degrees]
world: office
turns:
  - "turn left seventy-five degrees"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: turn 75° left\.'}
program: |
  P(V(1, do Move(0, 0, 1.309, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
