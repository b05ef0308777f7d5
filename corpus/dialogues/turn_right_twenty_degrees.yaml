name: turn right twenty degrees
tags: [do, turn, feet_degrees]
world: office
turns:
  - "turn right twenty degrees"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: turn 20° right\.'}
program: |
  P(V(1, do Move(0, 0, -0.3491, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
