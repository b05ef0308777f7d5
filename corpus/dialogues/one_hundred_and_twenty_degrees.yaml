name: one hundred and twenty degrees
tags: [numbers, turn, feet_degrees]
world: office
turns:
  - "turn right one hundred and twenty degrees"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: turn 120° right\.'}
program: |
  P(V(1, do Move(0, 0, -2.0944, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
